# The thesis's square (SPEC §2: 0.2 m side, 12 s lap) for the UR5 (configs/robots/ur5.urdf) with
# gravity, in a horizontal plane 0.3 m above the base, centred 0.45 m in front of it, the tool
# pointing straight down throughout (tool_orientation: roll π about x). The joint reference
# comes from damped-least-squares IK on the 6-D pose error, warm-started along the path from
# `start` (which picks the elbow-up, wrist-down branch); q̇d = J⁻¹ẋd, q̈d = J⁻¹(ẍd − J̇q̇d).
# Computed torque with the real model tracks it to micrometres (tests/path_placement_config_test.cpp).
name: ur5_square
iterations: 3
arm: {description: ../robots/ur5.urdf, payload: 0.5}
task:
  path: square
  center: [0, 0]
  placement:
    origin: [0.45, 0.1, 0.3]
    tool_orientation: [3.141592653589793, 0, 0]
    start: [0.3, -1.2, 1.6, -1.9, -1.57, 0.0]
plant: {gravity: 9.81}
sim: {dt: 0.001, control_period: 0.001}
controller: {type: computed_torque, gain: 20, model: real, feedforward: true}
output: {trace_iterations: [-1], trace_stride: 10}
