# The thesis's square (SPEC §2: 0.2 m side, 12 s lap) for the three-link planar arm
# (configs/robots/three_link_planar.urdf), horizontal, with the tool held at a fixed angle of
# 0.6 rad: task.path selects the Cartesian reference (analytic IK: the wrist point
# p − l3·(cos φ, sin φ), then the two-link IK on the elbow-negative branch), task.placement puts
# the path's plane on the arm's (the identity) and fixes the tool. Computed torque with the real
# model tracks it to micrometres (tests/unit/task/path_placement_config_test.cpp): max |p − pd| 0.44 µm per lap.
name: three_link_square
iterations: 3
arm: {description: ../robots/three_link_planar.urdf}
task:
  path: square
  center: [0.55, 0.45]
  placement: {tool_orientation: [0, 0, 0.6], elbow: negative}
sim: {dt: 0.001, control_period: 0.001}
controller: {type: computed_torque, gain: 20, model: real, feedforward: true}
output: {trace_iterations: [-1], trace_stride: 10}
