# The UR5 (configs/robots/ur5.urdf) with gravity, the forward CMAC (method 3) with the nominal
# model (the description without the 0.5 kg payload) at gain 1: C_M learns the 21 entries of
# M⁻¹'s upper triangle, C_F the 6 of −M⁻¹(V + G).
# In the thesis's form (Ĉ_M = I, Ĉ_F = 0 at the start, Table 4.1's gains) method 3 DIVERGES in
# lap 1 (|q̇| > 50 rad/s at t = 0.29 s): the arm falls under gravity before C_F has learnt it;
# with `cmac_f_prior: model` alone at 2 ms, since Ĉ_M = I is far from the UR5's M⁻¹ (its wrist
# entries are ~10²–10³). What it takes (docs/BEYOND.md (g), where every try is listed):
#   cmac_m_prior: model, cmac_f_prior: model   both networks start from the nominal model
#   nu: 0 (C_F), beta: 5000 (C_F)              C_F's leakage set an error floor (ε = ν·Ĉ_F at
#                                              rest: 175 mm); without it C_F integrates the payload
#   cmac_f: {inputs: [q1 … q6]}                the residual is gravity: a function of q
# With these the 0.5 kg payload's max tool error falls from 7.4 mm in lap 1 to 1.1 mm in lap 10
# (10 laps of 12 s; this file runs 3), where computed torque with the same nominal model at gain 1 keeps 0.82 m.
name: ur5_forward_cmac
iterations: 3
arm: {description: ../robots/ur5.urdf, payload: 0.5}
joint_task: {from: [0.0, -1.2, 1.0, -1.4, -1.57, 0.0], to: [0.8, -1.6, 1.6, -0.9, -1.0, 0.6], dwell: 1.0}
plant: {gravity: 9.81}
sim: {dt: 0.001, control_period: 0.001}
controller:
  type: forward_cmac
  method: 3
  gain: 1
  model: nominal
  feedforward: true
  cmac_m_prior: model
  cmac_f_prior: model
  beta: [0.05, 0.05, 0.05, 5000, 5000]
  nu: 0
  cmac_f: {inputs: [q1, q2, q3, q4, q5, q6]}
output: {trace_iterations: [-1], trace_stride: 10}
