# Beyond the thesis, study (g): the thesis's chapter-6 question on another arm (issue 15 item 6).
# The three-link planar arm (configs/robots/three_link_planar.urdf), horizontal, carries a
# payload at its tool, 0 to 2 kg, that the nominal model (the description without it) does not
# know. Per gain 0.5, 1 and 5: method 3 in the thesis's form (Ĉ_M starts at I, Ĉ_F at 0, Table
# 4.1's gains); method 3 started from the nominal model (cmac_m_prior, cmac_f_prior: model) with
# C_F over the joint angles only, β_F = 5000 and no leakage ν_F (what the UR5 needed,
# g_ur5.yaml); computed torque with the nominal model. The task is one key, `joint_task`: a
# min-jerk swing between two joint configurations and back, 6 s a lap (task.section_time 0.5).
# docs/BEYOND.md (g).
#   fdcmac run configs/beyond/g_*.yaml --out results/beyond
name: g_three_link
iterations: 10
arm: {description: ../robots/three_link_planar.urdf, payload: 0}
joint_task: {from: [0.3, -0.8, 0.5], to: [1.2, -1.6, 1.1], dwell: 1.0}
task: {section_time: 0.5}
sim: {dt: 0.001, control_period: 0.001}
controller: {method: 3, model: nominal, feedforward: true}
output: {trace_iterations: [-1], trace_stride: 50}
sweep:
  arm.payload: [0, 0.5, 1, 1.5, 2]
  zip:
    controller.type: [forward_cmac, forward_cmac, forward_cmac, forward_cmac, forward_cmac, forward_cmac,
                      computed_torque, computed_torque, computed_torque]
    controller.gain: [0.5, 1, 5, 0.5, 1, 5, 0.5, 1, 5]
    controller.cmac_m_prior: [none, none, none, model, model, model, none, none, none]
    controller.cmac_f_prior: [none, none, none, model, model, model, none, none, none]
    controller.beta: [[0.05, 0.05, 0.05, 5, 5], [0.05, 0.05, 0.05, 5, 5], [0.05, 0.05, 0.05, 5, 5],
                      [0.05, 0.05, 0.05, 5000, 5000], [0.05, 0.05, 0.05, 5000, 5000], [0.05, 0.05, 0.05, 5000, 5000],
                      [0.05, 0.05, 0.05, 5, 5], [0.05, 0.05, 0.05, 5, 5], [0.05, 0.05, 0.05, 5, 5]]
    controller.nu: [[0, 0, 0, 0.01, 0.01], [0, 0, 0, 0.01, 0.01], [0, 0, 0, 0.01, 0.01], 0, 0, 0,
                    [0, 0, 0, 0.01, 0.01], [0, 0, 0, 0.01, 0.01], [0, 0, 0, 0.01, 0.01]]
    controller.cmac_f.inputs: [[q1, q2, q3, dq1, dq2, dq3, q1d, q2d, q3d, dq1d, dq2d, dq3d, ddq1d, ddq2d, ddq3d],
                               [q1, q2, q3, dq1, dq2, dq3, q1d, q2d, q3d, dq1d, dq2d, dq3d, ddq1d, ddq2d, ddq3d],
                               [q1, q2, q3, dq1, dq2, dq3, q1d, q2d, q3d, dq1d, dq2d, dq3d, ddq1d, ddq2d, ddq3d],
                               [q1, q2, q3], [q1, q2, q3], [q1, q2, q3],
                               [q1, q2, q3, dq1, dq2, dq3, q1d, q2d, q3d, dq1d, dq2d, dq3d, ddq1d, ddq2d, ddq3d],
                               [q1, q2, q3, dq1, dq2, dq3, q1d, q2d, q3d, dq1d, dq2d, dq3d, ddq1d, ddq2d, ddq3d],
                               [q1, q2, q3, dq1, dq2, dq3, q1d, q2d, q3d, dq1d, dq2d, dq3d, ddq1d, ddq2d, ddq3d]]
