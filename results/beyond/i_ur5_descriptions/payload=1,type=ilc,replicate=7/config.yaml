# fdcmac resolved experiment config: every key with the value used (docs/config.md)
name: "i_ur5_descriptions_payload-1_type-ilc_replicate-7"
iterations: 6
seed: 1
replicate: 7
arm:
  payload: 1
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
    seed: 1698318700283910027
sim:
  dt: 0.001
  control_period: 0.001
  max_joint_speed: 50
  max_torque: 10000
controller:
  type: ilc
  gain: 20
  model: nominal
  feedforward: true
  feedback: computed_torque
  learning_p: [3.09, 5.69, 1.4, 0.0351, 0.00679, 0.00038]
  learning_d: [0.77, 1.42, 0.35, 0.0088, 0.0017, 9.5e-05]
  learning_shift: 0.2
  q_filter: butterworth
  q_cutoff: 1
output:
  trace_iterations: [1, -1]
  trace_stride: 50
