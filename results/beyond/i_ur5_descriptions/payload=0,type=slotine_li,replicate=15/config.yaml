# fdcmac resolved experiment config: every key with the value used (docs/config.md)
name: "i_ur5_descriptions_payload-0_type-slotine_li_replicate-15"
iterations: 6
seed: 1
replicate: 15
arm:
  payload: 0
  description: "arm_description.urdf"
model:
  description: "model_description.urdf"
task:
  section_time: 0.5
joint_task:
  from: [0, -1.2, 1, -1.4, -1.57, 0]
  to: [0.8, -1.6, 1.6, -0.9, -1, 0.6]
  dwell: 1
plant:
  gravity: [0, 0, -9.81]
  friction:
    viscous: [0.5, 0.5, 0.3, 0.05, 0.05, 0.02]
    coulomb: [1, 1, 0.5, 0.1, 0.1, 0.05]
    smoothing: 0.01
  sensor_noise:
    q_std: [0.0001, 0.0001, 0.0001, 0.0001, 0.0001, 0.0001]
    dq_std: [0.001, 0.001, 0.001, 0.001, 0.001, 0.001]
    seed: 3402808438778443156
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
  kd: [29.3, 53.9, 13.2, 0.332, 0.0643, 0.0036]
  link_adaptation: [10, 1, 0.01]
output:
  trace_iterations: [1, -1]
  trace_stride: 50
