# The three-link planar arm (configs/robots/three_link_planar.urdf), horizontal, computed
# torque with the nominal model (the description without the 0.3 kg payload) at gain 5.
name: three_link_computed_torque
iterations: 3
arm: {description: ../robots/three_link_planar.urdf, payload: 0.3}
joint_task: {from: [0.3, -0.8, 0.5], to: [1.2, -1.6, 1.1], dwell: 1.0}
controller: {type: computed_torque, gain: 5, model: nominal, feedforward: true}
