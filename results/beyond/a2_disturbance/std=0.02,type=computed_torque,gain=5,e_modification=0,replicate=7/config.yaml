# fdcmac resolved experiment config: every key with the value used (docs/config.md)
name: "a2_disturbance_std-0.02_type-computed_torque_gain-5_e_modification-0_replicate-7"
iterations: 50
seed: 1
replicate: 7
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
  friction:
    viscous: [0.05, 0.05]
    coulomb: [0.02, 0.02]
    smoothing: 0.01
  disturbance:
    type: random
    std: [0.02, 0.02]
    bandwidth: 2
    components: 32
    seed: 3396571193579803868
sim:
  dt: 0.001
  control_period: 0.001
  max_joint_speed: 50
  max_torque: 10000
controller:
  type: computed_torque
  gain: 5
  model: nominal
  feedforward: true
output:
  trace_iterations: [1, -1]
  trace_stride: 10
