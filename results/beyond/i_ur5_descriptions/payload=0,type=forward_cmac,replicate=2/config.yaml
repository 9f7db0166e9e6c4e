# fdcmac resolved experiment config: every key with the value used (docs/config.md)
name: "i_ur5_descriptions_payload-0_type-forward_cmac_replicate-2"
iterations: 6
seed: 1
replicate: 2
arm:
  payload: 0
  description: "arm_description.urdf"
model:
  description: "model_description.urdf"
task:
  section_time: 0.5
joint_task:
  from: [0, -1.2, 1, -1.4, -1.57, 0]
  to: [0.8, -1.6, 1.6, -0.9, -1, 0.6]
  dwell: 1
plant:
  gravity: [0, 0, -9.81]
  friction:
    viscous: [0.5, 0.5, 0.3, 0.05, 0.05, 0.02]
    coulomb: [1, 1, 0.5, 0.1, 0.1, 0.05]
    smoothing: 0.01
  sensor_noise:
    q_std: [0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001]
    dq_std: [0.001, 0.001, 0.001, 0.001, 0.001, 0.001]
    seed: 1429332504296997175
sim:
  dt: 0.001
  control_period: 0.001
  max_joint_speed: 50
  max_torque: 10000
controller:
  type: forward_cmac
  gain: 20
  model: nominal
  feedforward: true
  method: 3
  g1: 20
  g2: 20
  alpha: 0.01
  beta: [0.05, 0.05, 0.05, 5000, 5000]
  nu: [0, 0, 0, 0, 0]
  gamma: [1000, 1000, 1000, 0, 0]
  lyapunov_q: 1
  pd_floor: 0.01
  leakage: whole
  cmac_f_prior: model
  cmac_m_prior: model
  cmac_m:
    inputs: [q1, q2, q3, q4, q5, q6, dq1, dq2, dq3, dq4, dq5, dq6]
    domain: {q1: [-3.141592653589793, 3.141592653589793], q2: [-3.141592653589793, 3.141592653589793], q3: [-3.141592653589793, 3.141592653589793], q4: [-3.141592653589793, 3.141592653589793], q5: [-3.141592653589793, 3.141592653589793], q6: [-3.141592653589793, 3.141592653589793], dq1: [-1.0375, 1.0375], dq2: [-1, 1], dq3: [-1, 1], dq4: [-1, 1], dq5: [-1, 1], dq6: [-1, 1]}
    cells: {q1: 8, q2: 8, q3: 8, q4: 8, q5: 8, q6: 8, dq1: 8, dq2: 8, dq3: 8, dq4: 8, dq5: 8, dq6: 8}
    layers: 16
    table_size: 65536
    hashed: true
  cmac_f:
    inputs: [q1, q2, q3, q4, q5, q6]
    domain: {q1: [-3.141592653589793, 3.141592653589793], q2: [-3.141592653589793, 3.141592653589793], q3: [-3.141592653589793, 3.141592653589793], q4: [-3.141592653589793, 3.141592653589793], q5: [-3.141592653589793, 3.141592653589793], q6: [-3.141592653589793, 3.141592653589793]}
    cells: {q1: 8, q2: 8, q3: 8, q4: 8, q5: 8, q6: 8}
    layers: 16
    table_size: 65536
    hashed: true
output:
  trace_iterations: [1, -1]
  trace_stride: 50
