# The thesis's square (SPEC §2: 0.2 m side, 12 s lap) for the UR5 (configs/robots/ur5.urdf) with
# gravity, in a horizontal plane 0.35 m above the base, centred under the tool's position at the
# UR "home" pose (0, −π/2, π/2, −π/2, −π/2, 0), the tool pointing straight down throughout (its
# orientation there: roll π, yaw π/2). The joint reference comes from damped-least-squares IK on
# the 6-D pose error, warm-started along the path from `start` (home: it picks the elbow-up,
# wrist-down branch); q̇d = J⁻¹ẋd, q̈d = J⁻¹(ẍd − J̇q̇d). Computed torque with the real model
# tracks it to micrometres (tests/unit/task/path_placement_config_test.cpp): max |p − pd| 5.1 µm per lap at
# gain 200. The floor is the zero-order hold of the torque under gravity (G(q) changes within a
# step) and falls as 1/gain: 53 µm at gain 20, 0.4 µm at gain 20 without gravity.
name: ur5_square
iterations: 3
arm: {description: ../robots/ur5.urdf, payload: 0.5}
task:
  path: square
  center: [0, 0]
  placement:
    origin: [-0.49, -0.11, 0.35]
    tool_orientation: [3.141592653589793, 0, 1.5707963267948966]
    start: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]
plant: {gravity: 9.81}
sim: {dt: 0.001, control_period: 0.001}
controller: {type: computed_torque, gain: 200, model: real, feedforward: true}
output: {trace_iterations: [-1], trace_stride: 10}
