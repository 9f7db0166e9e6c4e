# The thesis's square (SPEC §2: 0.2 m side, 12 s lap) in a VERTICAL plane (the base frame's x-z
# plane: rotation [pi/2, 0, 0]) under gravity, for the UR5 as ROS-Industrial publishes it
# (configs/robots/ur5_ros_industrial.urdf), centred at the tool's position at the
# pose `start`, the tool holding its orientation there (`fdcmac describe ... --q` prints both).
# Damped-least-squares IK on the 6-D pose error, warm-started from `start`; computed torque with
# the real model.
name: ur5_ros_industrial_vertical_square
iterations: 3
arm: {description: ../robots/ur5_ros_industrial.urdf, payload: 0.5}
task:
  path: square
  center: [0, 0]
  placement:
    origin: [0.469034, 0.109216, 0.356549]
    rotation: [1.5707963267948966, 0, 0]
    tool_orientation: [0.0272535, 1.54158, 0.0272651]
    start: [0, -1.6, 1.8, -1.8, -1.57, 0]
plant: {gravity: 9.81}
sim: {dt: 0.001, control_period: 0.001}
controller: {type: computed_torque, gain: 200, model: real, feedforward: true}
output: {trace_iterations: [-1], trace_stride: 10}
