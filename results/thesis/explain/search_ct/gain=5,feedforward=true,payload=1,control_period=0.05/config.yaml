# fdcmac resolved experiment config: every key with the value used (docs/config.md)
name: "search_ct_gain-5_feedforward-true_payload-1_control_period-0.05"
iterations: 50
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
sim:
  dt: 0.001
  control_period: 0.05
  max_joint_speed: 50
  max_torque: 10000
controller:
  type: computed_torque
  gain: 5
  model: nominal
  feedforward: true
output:
  trace_iterations: [1]
  trace_stride: 12000
