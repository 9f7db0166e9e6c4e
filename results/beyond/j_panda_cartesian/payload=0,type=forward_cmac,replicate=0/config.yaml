# fdcmac resolved experiment config: every key with the value used (docs/config.md)
name: "j_panda_cartesian_payload-0_type-forward_cmac_replicate-0"
iterations: 8
seed: 1
replicate: 0
arm:
  payload: 0
  tip: "panda_link8"
  description: "arm_description.urdf"
task:
  path: square
  center: [0, 0]
  side: 0.2
  accel: 0.4
  section_time: 0.5
  direction: ccw
  placement:
    origin: [0.427177, 0, 0.620434]
    rotation: [1.5707963267948966, 0, 0]
    tool_orientation: [0, -3.141592653589793, 2.34159]
    start: [0, -0.4, 0, -2, 0, 1.6, 0.8]
    posture: [0, -0.4, 0, -2, 0, 1.6, 0.8]
    ik_tolerance: 1e-06
    min_singular_value: 0.01
plant:
  gravity: [0, 0, -9.81]
  sensor_noise:
    q_std: [0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001]
    dq_std: [0.001, 0.001, 0.001, 0.001, 0.001, 0.001, 0.001]
    seed: 467273040313270632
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
    inputs: [q1, q2, q3, q4, q5, q6, q7, dq1, dq2, dq3, dq4, dq5, dq6, dq7]
    domain: {q1: [-3.141592653589793, 3.141592653589793], q2: [-3.141592653589793, 3.141592653589793], q3: [-3.141592653589793, 3.141592653589793], q4: [-3.141592653589793, 3.141592653589793], q5: [-3.141592653589793, 3.141592653589793], q6: [-3.141592653589793, 3.141592653589793], q7: [-3.141592653589793, 3.141592653589793], dq1: [-1, 1], dq2: [-1, 1], dq3: [-1, 1], dq4: [-1, 1], dq5: [-1, 1], dq6: [-1, 1], dq7: [-1, 1]}
    cells: {q1: 8, q2: 8, q3: 8, q4: 8, q5: 8, q6: 8, q7: 8, dq1: 8, dq2: 8, dq3: 8, dq4: 8, dq5: 8, dq6: 8, dq7: 8}
    layers: 16
    table_size: 65536
    hashed: true
  cmac_f:
    inputs: [q1, q2, q3, q4, q5, q6, q7]
    domain: {q1: [-3.141592653589793, 3.141592653589793], q2: [-3.141592653589793, 3.141592653589793], q3: [-3.141592653589793, 3.141592653589793], q4: [-3.141592653589793, 3.141592653589793], q5: [-3.141592653589793, 3.141592653589793], q6: [-3.141592653589793, 3.141592653589793], q7: [-3.141592653589793, 3.141592653589793]}
    cells: {q1: 8, q2: 8, q3: 8, q4: 8, q5: 8, q6: 8, q7: 8}
    layers: 16
    table_size: 65536
    hashed: true
output:
  trace_iterations: [1, -1]
  trace_stride: 50
