# fdcmac resolved experiment config: every key with the value used (docs/config.md)
name: "e_sensor_noise_dq_std-0.001_type-slotine_li_gain-0.5_deadzone-0_replicate-18"
iterations: 50
seed: 1
replicate: 18
arm:
  m1: 0.6
  m2: 0.6
  l1: 1
  l2: 1
  payload: 1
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
    seed: 1630959561065903373
sim:
  dt: 0.001
  control_period: 0.001
  max_joint_speed: 50
  max_torque: 10000
controller:
  type: slotine_li
  gain: 0.5
  model: nominal
  feedforward: true
  lambda: 1.38
  kd: [4.8, 2.2]
  adaptation: [1000, 1000, 1000, 10, 10]
  param_floor: 0.2
output:
  trace_iterations: [1, -1]
  trace_stride: 10
