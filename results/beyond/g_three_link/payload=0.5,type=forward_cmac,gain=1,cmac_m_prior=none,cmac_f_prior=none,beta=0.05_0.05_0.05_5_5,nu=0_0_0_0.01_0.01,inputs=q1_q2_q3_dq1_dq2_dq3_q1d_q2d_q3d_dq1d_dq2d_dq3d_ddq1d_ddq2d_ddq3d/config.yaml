# fdcmac resolved experiment config: every key with the value used (docs/config.md)
name: "g_three_link_payload-0.5_type-forward_cmac_gain-1_cmac_m_prior-none_cmac_f_prior-none_beta-0.05_0.05_0.05_5_5_nu-0_0_0_0.01_0.01_inputs-q1_q2_q3_dq1_dq2_dq3_q1d_q2d_q3d_dq1d_dq2d_dq3d_ddq1d_ddq2d_ddq3d"
iterations: 10
arm:
  payload: 0.5
  description: "arm_description.urdf"
task:
  section_time: 0.5
joint_task:
  from: [0.3, -0.8, 0.5]
  to: [1.2, -1.6, 1.1]
  dwell: 1
plant:
  gravity: [0, 0, 0]
sim:
  dt: 0.001
  control_period: 0.001
  max_joint_speed: 50
  max_torque: 10000
controller:
  type: forward_cmac
  gain: 1
  model: nominal
  feedforward: true
  method: 3
  g1: 1
  g2: 1
  alpha: 0.01
  beta: [0.05, 0.05, 0.05, 5, 5]
  nu: [0, 0, 0, 0.01, 0.01]
  gamma: [1000, 1000, 1000, 0, 0]
  lyapunov_q: 1
  pd_floor: 0.01
  leakage: whole
  cmac_m:
    inputs: [q1, q2, q3, dq1, dq2, dq3, q1d, q2d, q3d, dq1d, dq2d, dq3d, ddq1d, ddq2d, ddq3d]
    domain: {q1: [-3.141592653589793, 3.141592653589793], q2: [-3.141592653589793, 3.141592653589793], q3: [-3.141592653589793, 3.141592653589793], dq1: [-1.1546874999999999, 1.1546874999999999], dq2: [-1.0375, 1.0375], dq3: [-1, 1], q1d: [-3.141592653589793, 3.141592653589793], q2d: [-3.141592653589793, 3.141592653589793], q3d: [-3.141592653589793, 3.141592653589793], dq1d: [-1.1546874999999999, 1.1546874999999999], dq2d: [-1.0375, 1.0375], dq3d: [-1, 1], ddq1d: [-1.72379673578125, 1.72379673578125], ddq2d: [-1.5433748762500001, 1.5433748762500001], ddq3d: [-1.1825311571875003, 1.1825311571875003]}
    cells: {q1: 8, q2: 8, q3: 8, dq1: 8, dq2: 8, dq3: 8, q1d: 8, q2d: 8, q3d: 8, dq1d: 8, dq2d: 8, dq3d: 8, ddq1d: 8, ddq2d: 8, ddq3d: 8}
    layers: 16
    table_size: 65536
    hashed: true
  cmac_f:
    inputs: [q1, q2, q3, dq1, dq2, dq3, q1d, q2d, q3d, dq1d, dq2d, dq3d, ddq1d, ddq2d, ddq3d]
    domain: {q1: [-3.141592653589793, 3.141592653589793], q2: [-3.141592653589793, 3.141592653589793], q3: [-3.141592653589793, 3.141592653589793], dq1: [-1.1546874999999999, 1.1546874999999999], dq2: [-1.0375, 1.0375], dq3: [-1, 1], q1d: [-3.141592653589793, 3.141592653589793], q2d: [-3.141592653589793, 3.141592653589793], q3d: [-3.141592653589793, 3.141592653589793], dq1d: [-1.1546874999999999, 1.1546874999999999], dq2d: [-1.0375, 1.0375], dq3d: [-1, 1], ddq1d: [-1.72379673578125, 1.72379673578125], ddq2d: [-1.5433748762500001, 1.5433748762500001], ddq3d: [-1.1825311571875003, 1.1825311571875003]}
    cells: {q1: 8, q2: 8, q3: 8, dq1: 8, dq2: 8, dq3: 8, q1d: 8, q2d: 8, q3d: 8, dq1d: 8, dq2d: 8, dq3d: 8, ddq1d: 8, ddq2d: 8, ddq3d: 8}
    layers: 16
    table_size: 65536
    hashed: true
output:
  trace_iterations: [-1]
  trace_stride: 50
