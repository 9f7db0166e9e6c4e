# The thesis's square (SPEC §2: 0.2 m side, 12 s lap) in a VERTICAL plane (the base frame's x-z
# plane: rotation [pi/2, 0, 0]) under gravity, for the UR5 (configs/robots/ur5.urdf), centred at
# the tool's position at the UR "home" pose `start` (0, -pi/2, pi/2, -pi/2, -pi/2, 0), the tool
# pointing straight down throughout (roll pi, yaw pi/2 there; `fdcmac describe ... --q` prints
# both). Damped-least-squares IK on the 6-D pose error, warm-started from `start`; computed torque
# with the real model.
name: ur5_vertical_square
iterations: 3
arm: {description: ../robots/ur5.urdf, payload: 0.5}
task:
  path: square
  center: [0, 0]
  placement:
    origin: [-0.486899, -0.10915, 0.431859]
    rotation: [1.5707963267948966, 0, 0]
    tool_orientation: [3.141592653589793, 0, 1.5707963267948966]
    start: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]
plant: {gravity: 9.81}
sim: {dt: 0.001, control_period: 0.001}
controller: {type: computed_torque, gain: 200, model: real, feedforward: true}
output: {trace_iterations: [-1], trace_stride: 10}
