# The thesis's square (SPEC §2: 0.2 m side, 12 s lap) in a VERTICAL plane (the base frame's x-z
# plane: rotation [pi/2, 0, 0]) under gravity, for Kinova's Gen3 6-joint arm
# (configs/robots/kinova_gen3_6dof.urdf as published), centred at the tool's position at the
# pose `start`, the tool holding its orientation there (`fdcmac describe ... --q` prints both).
# Damped-least-squares IK on the 6-D pose error, warm-started from `start`; computed torque with
# the real model.
name: kinova_gen3_6dof_vertical_square
iterations: 3
arm: {description: ../robots/kinova_gen3_6dof.urdf, payload: 0.5}
task:
  path: square
  center: [0, 0]
  placement:
    origin: [-0.317281, 0.00135312, 0.587164]
    rotation: [1.5707963267948966, 0, 0]
    tool_orientation: [0, 2.3, 3.14158]
    start: [0, 0.3, 1.8, 0, 0.8, 0]
plant: {gravity: 9.81}
sim: {dt: 0.001, control_period: 0.001}
controller: {type: computed_torque, gain: 200, model: real, feedforward: true}
output: {trace_iterations: [-1], trace_stride: 10}
