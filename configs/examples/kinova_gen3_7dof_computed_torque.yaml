# Kinova Gen3, 7 joints (configs/robots/kinova_gen3_7dof.urdf, Kinova's own description as
# published) with gravity: computed torque with the real model, every joint swinging between two
# poses inside the description's position limits (joints 2, 4, 6; 1, 3, 5, 7 are continuous) and
# back each 12 s lap (min-jerk). The chain is the description's single root-to-tip path, base_link
# to EndEffector_Link (no arm.base or arm.tip needed).
name: kinova_gen3_7dof_computed_torque
iterations: 3
arm: {description: ../robots/kinova_gen3_7dof.urdf, payload: 0.5}
joint_task: {from: [0.0, 0.3, 0.0, 1.8, 0.0, 0.8, 0.0], to: [0.6, 0.7, 0.4, 1.2, 0.5, 1.2, 0.6], dwell: 1.0}
plant: {gravity: 9.81}
sim: {dt: 0.001, control_period: 0.001}
controller: {type: computed_torque, gain: 20, model: real, feedforward: true}
output: {trace_iterations: [-1], trace_stride: 10}
