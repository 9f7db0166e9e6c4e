# fdcmac resolved experiment config: every key with the value used (docs/config.md)
name: "f_generalization_scratch_task-path_figure_eight_center_0_1.1_start_angle_-1.5707963267948966_type-computed_torque"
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
  path: figure_eight
  center: [0, 1.1]
  half_width: 0.1
  period: 12
  start_angle: -1.5707963267948966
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
