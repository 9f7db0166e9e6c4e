# fdcmac resolved experiment config: every key with the value used (docs/config.md)
name: "k_model_perturbation_fraction-0.1_type-computed_torque_gain-0.5_replicate-5"
iterations: 50
seed: 1
replicate: 5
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
  fraction: 0.1
  target: model
  distribution: uniform
  seed: 2640654893673571868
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
  type: computed_torque
  gain: 0.5
  model: nominal
  feedforward: true
output:
  trace_iterations: [1, -1]
  trace_stride: 10
