# The thesis's square (SPEC §2: 0.2 m side, 12 s lap) in the gripper arm's own plane, which is
# VERTICAL: configs/robots/three_link_gripper.urdf mounts the three-link arm on a base frame turned
# by Rx(pi/2), so the arm's x-y plane is the world's x-z plane. The chain starts at that turned
# frame (`arm.base: base`), where the planar analytic IK works (the arm's plane is the chain base's
# x-y plane), and gravity is given in it: the world's (0, 0, -9.81) m/s^2 is (0, -9.81, 0) in the
# turned frame (Rx(pi/2)^T applied to it). The fingers past `arm.tip: hand` are ignored (0.1 kg;
# `lump_past_tip: true` lumps them into the hand at their zero opening instead). The tool holds
# yaw 1.8 rad (its angle at q = (0.3, 0.9, 0.6), whose tool point is the square's centre);
# computed torque with the real model.
name: three_link_gripper_vertical_square
iterations: 3
arm: {description: ../robots/three_link_gripper.urdf, base: base, tip: hand}
task:
  path: square
  center: [0.3, 0.6]
  placement:
    tool_orientation: [0, 0, 0]
plant: {gravity: [0, -9.81, 0]}
sim: {dt: 0.001, control_period: 0.001}
controller: {type: computed_torque, gain: 200, model: real, feedforward: true}
output: {trace_iterations: [-1], trace_stride: 10}
