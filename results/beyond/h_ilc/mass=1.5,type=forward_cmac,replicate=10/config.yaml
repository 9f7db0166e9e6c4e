# fdcmac resolved experiment config: every key with the value used (docs/config.md)
name: "h_ilc_mass-1.5_type-forward_cmac_replicate-10"
iterations: 50
seed: 1
replicate: 10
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
task:
  center: [0, 1.2]
  side: 0.2
  accel: 0.1
  section_time: 1
  direction: ccw
plant:
  gravity: 0
  sensor_noise:
    q_std: [0.0001, 0.0001]
    dq_std: [0.001, 0.001]
    seed: 101793430834078328
  payload_schedule:
    mass: 1.5
    pick_at: 0
    drop_at: 0.99999
    from_iteration: 26
sim:
  dt: 0.001
  control_period: 0.001
  max_joint_speed: 50
  max_torque: 10000
controller:
  type: forward_cmac
  gain: 0.5
  model: nominal
  feedforward: true
  method: 3
  g1: [[0.5, 0], [0, 0.5]]
  g2: [[0.5, 0], [0, 0.5]]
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
