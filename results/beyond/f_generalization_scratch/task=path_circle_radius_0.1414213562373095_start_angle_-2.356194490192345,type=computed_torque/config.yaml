# fdcmac resolved experiment config: every key with the value used (docs/config.md)
name: "f_generalization_scratch_task-path_circle_radius_0.1414213562373095_start_angle_-2.356194490192345_type-computed_torque"
iterations: 10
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
  path: circle
  center: [0, 1.2]
  radius: 0.1414213562373095
  period: 12
  start_angle: -2.356194490192345
  direction: ccw
  timing: rest_to_rest
  max_speed: 1
  max_accel: 10
  min_abs_sin_q2: 0.05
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
