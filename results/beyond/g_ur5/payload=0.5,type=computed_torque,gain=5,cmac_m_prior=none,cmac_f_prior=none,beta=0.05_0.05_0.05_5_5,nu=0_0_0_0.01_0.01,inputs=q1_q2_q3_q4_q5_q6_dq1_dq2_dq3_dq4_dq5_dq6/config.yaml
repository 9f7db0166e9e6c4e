# fdcmac resolved experiment config: every key with the value used (docs/config.md)
name: "g_ur5_payload-0.5_type-computed_torque_gain-5_cmac_m_prior-none_cmac_f_prior-none_beta-0.05_0.05_0.05_5_5_nu-0_0_0_0.01_0.01_inputs-q1_q2_q3_q4_q5_q6_dq1_dq2_dq3_dq4_dq5_dq6"
iterations: 10
arm:
  payload: 0.5
  description: "arm_description.urdf"
task:
  section_time: 0.5
joint_task:
  from: [0, -1.2, 1, -1.4, -1.57, 0]
  to: [0.8, -1.6, 1.6, -0.9, -1, 0.6]
  dwell: 1
plant:
  gravity: [0, 0, -9.81]
sim:
  dt: 0.001
  control_period: 0.001
  max_joint_speed: 50
  max_torque: 10000
controller:
  type: computed_torque
  gain: 5
  model: nominal
  feedforward: true
output:
  trace_iterations: [-1]
  trace_stride: 50
