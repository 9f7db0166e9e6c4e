# fdcmac resolved experiment config: every key with the value used (docs/config.md)
name: "h_ilc_mass-1.5_type-ilc_replicate-18"
iterations: 50
seed: 1
replicate: 18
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
    seed: 1630959561065903373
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
