# The three-link planar arm (configs/robots/three_link_planar.urdf), horizontal, the forward
# CMAC (method 3) with the nominal model (the description without the 0.3 kg payload) at gain 1:
# the same controller keys as on the two-link arm; C_M learns the 6 entries of M⁻¹'s upper
# triangle, C_F the 3 of −M⁻¹V, both over all 15 joint signals (issue 15).
name: three_link_forward_cmac
iterations: 5
arm: {description: ../robots/three_link_planar.urdf, payload: 0.3}
joint_task: {from: [0.3, -0.8, 0.5], to: [1.2, -1.6, 1.1], dwell: 1.0}
controller: {type: forward_cmac, method: 3, gain: 1, model: nominal}
