# Candidate explanation (docs/REPRODUCTION.md), hypothesis 'mass_error': the controller's model underestimates m2 by 0.5 kg (plant m2 = 1.1 kg, model m2 = 0.6 kg).
# Otherwise identical to configs/thesis/ct_real_k0.5.yaml.
name: ct_real_k0.5__mass_error
iterations: 50
arm: {m1: 0.6, m2: 0.6, l1: 1.0, l2: 1.0, payload: 0.5}
task: {center: [0.0, 1.2], side: 0.2, section_time: 1.0, direction: ccw}
sim: {dt: 0.001, control_period: 0.001}
controller:
  type: computed_torque
  gain: 0.5
  model: nominal
  feedforward: true
output: {trace_iterations: [1, -1], trace_stride: 10}
