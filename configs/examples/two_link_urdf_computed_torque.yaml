# The thesis arm from configs/robots/two_link.urdf through the n-joint pipeline, computed
# torque (real model, gain 5) on a joint-space swing.
name: two_link_urdf_computed_torque
iterations: 3
arm: {description: ../robots/two_link.urdf}
joint_task: {from: [0.8, -1.8], to: [1.4, -1.2], dwell: 1.0}
controller: {type: computed_torque, gain: 5, model: real, feedforward: true}
