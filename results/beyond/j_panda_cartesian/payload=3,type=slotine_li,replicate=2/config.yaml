# fdcmac resolved experiment config: every key with the value used (docs/config.md)
name: "j_panda_cartesian_payload-3_type-slotine_li_replicate-2"
iterations: 8
seed: 1
replicate: 2
arm:
  payload: 3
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
    seed: 1429332504296997175
sim:
  dt: 0.001
  control_period: 0.001
  max_joint_speed: 50
  max_torque: 10000
controller:
  type: slotine_li
  gain: 20
  model: nominal
  feedforward: true
  lambda: 1.06
  kd: [12.7, 35.9, 21.2, 15, 0.52, 0.62, 0.093]
  link_adaptation: [10, 10, 10]
output:
  trace_iterations: [1, -1]
  trace_stride: 50
