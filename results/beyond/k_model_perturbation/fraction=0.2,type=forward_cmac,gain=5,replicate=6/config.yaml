# fdcmac resolved experiment config: every key with the value used (docs/config.md)
name: "k_model_perturbation_fraction-0.2_type-forward_cmac_gain-5_replicate-6"
iterations: 50
seed: 1
replicate: 6
arm:
  m1: 0.6
  m2: 0.6
  l1: 1
  l2: 1
  payload: 0
model:
  m1: 0.6
  m2: 0.6
  l1: 1
  l2: 1
perturbation:
  fraction: 0.2
  target: model
  distribution: uniform
  seed: 2430398920785856782
task:
  center: [0, 1.2]
  side: 0.2
  accel: 0.1
  section_time: 1
  direction: ccw
sim:
  dt: 0.001
  control_period: 0.001
  max_joint_speed: 50
  max_torque: 10000
controller:
  type: forward_cmac
  gain: 5
  model: nominal
  feedforward: true
  method: 3
  g1: [[5, 0], [0, 5]]
  g2: [[5, 0], [0, 5]]
  alpha: 0.01
  beta: [0.05, 0.05, 0.05, 5, 5]
  nu: [0, 0, 0, 0.01, 0.01]
  gamma: [1000, 1000, 1000, 0, 0]
  lyapunov_q: [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]]
  pd_floor: 0.01
  leakage: whole
  cmac_m:
    inputs: [q1, q2, dq1, dq2, q1d, q2d, dq1d, dq2d, ddq1d, ddq2d]
    domain: {q1: [0, 3.141592653589793], q2: [-3.141592653589793, 0], dq1: [-1, 1], dq2: [-1, 1], q1d: [0, 3.141592653589793], q2d: [-3.141592653589793, 0], dq1d: [-1, 1], dq2d: [-1, 1], ddq1d: [-1, 1], ddq2d: [-1, 1]}
    cells: {q1: 8, q2: 8, dq1: 8, dq2: 8, q1d: 8, q2d: 8, dq1d: 8, dq2d: 8, ddq1d: 8, ddq2d: 8}
    layers: 16
    table_size: 65536
    hashed: true
  cmac_f:
    inputs: [q1, q2, dq1, dq2, q1d, q2d, dq1d, dq2d, ddq1d, ddq2d]
    domain: {q1: [0, 3.141592653589793], q2: [-3.141592653589793, 0], dq1: [-1, 1], dq2: [-1, 1], q1d: [0, 3.141592653589793], q2d: [-3.141592653589793, 0], dq1d: [-1, 1], dq2d: [-1, 1], ddq1d: [-1, 1], ddq2d: [-1, 1]}
    cells: {q1: 8, q2: 8, dq1: 8, dq2: 8, q1d: 8, q2d: 8, dq1d: 8, dq2d: 8, ddq1d: 8, ddq2d: 8}
    layers: 16
    table_size: 65536
    hashed: true
output:
  trace_iterations: [1, -1]
  trace_stride: 10
