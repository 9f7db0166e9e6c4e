# fdcmac resolved experiment config: every key with the value used (docs/config.md)
name: "h_ilc_mass-0_type-ilc_replicate-16"
iterations: 50
seed: 1
replicate: 16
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
    seed: 1126312458960921864
sim:
  dt: 0.001
  control_period: 0.001
  max_joint_speed: 50
  max_torque: 10000
controller:
  type: ilc
  gain: 0.5
  model: nominal
  feedforward: true
  feedback: computed_torque
  learning_p: 0.02
  learning_d: 0.3
  learning_shift: 0.5
  q_filter: butterworth
  q_cutoff: 1
output:
  trace_iterations: [1, -1]
  trace_stride: 10
