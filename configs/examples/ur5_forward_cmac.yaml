# The UR5 (configs/robots/ur5.urdf) with gravity, the forward CMAC (method 3) with the real model
# at gain 1: C_M learns the 21 entries of M⁻¹'s upper triangle, C_F the 6 of −M⁻¹(V + G), both
# over q1…q6, dq1…dq6 (the default when all 30 joint signals exceed a CMAC's 16 inputs).
# Result so far: it DIVERGES in lap 1 (|q̇| > 50 rad/s at t = 0.285 s; gain 5 at 0.246 s): from
# the thesis's start Ĉ_M = I, Ĉ_F = 0 the arm falls under gravity before C_F has learnt it, and
# with `cmac_f_prior: model` (Ĉ_F = −M̂⁻¹(V̂ + Ĝ)) the start is worse (2 ms): Ĉ_M = I is far from
# the UR5's M⁻¹ (its wrist entries are ~10²–10³), so τ = Ĉ_M⁻¹(…) is scaled wrongly.
name: ur5_forward_cmac
iterations: 3
arm: {description: ../robots/ur5.urdf, payload: 0.5}
joint_task: {from: [0.0, -1.2, 1.0, -1.4, -1.57, 0.0], to: [0.8, -1.6, 1.6, -0.9, -1.0, 0.6], dwell: 1.0}
plant: {gravity: 9.81}
sim: {dt: 0.001, control_period: 0.001}
controller: {type: forward_cmac, method: 3, gain: 1, model: real, feedforward: true}
output: {trace_iterations: [-1], trace_stride: 10}
