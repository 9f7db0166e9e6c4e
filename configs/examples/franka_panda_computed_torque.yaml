# Franka Emika Panda, 7 joints (configs/robots/franka_panda.urdf: franka_ros's xacro expanded by
# hand, the maker's numbers; the inertials are the published identification of Gaz et al.) with
# gravity: computed torque with the real model. The description is a tree (each link has a
# self-collision frame panda_linkN_sc), so the chain is named: to the flange panda_link8. Every
# joint swings inside the description's position limits (joint 4 in [-3.07, -0.07], joint 6 in
# [-0.02, 3.75] rad) and back each 12 s lap.
name: franka_panda_computed_torque
iterations: 3
arm: {description: ../robots/franka_panda.urdf, tip: panda_link8, payload: 0.5}
joint_task: {from: [0.0, -0.4, 0.0, -2.0, 0.0, 1.6, 0.8], to: [0.6, 0.2, 0.4, -1.5, 0.4, 2.0, 1.2], dwell: 1.0}
plant: {gravity: 9.81}
sim: {dt: 0.001, control_period: 0.001}
controller: {type: computed_torque, gain: 20, model: real, feedforward: true}
output: {trace_iterations: [-1], trace_stride: 10}
