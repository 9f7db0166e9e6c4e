# Candidate explanation (docs/REPRODUCTION.md), hypothesis 'no_ff': without the q̈d feed-forward term (SPEC §7 feedforward: false).
# Otherwise identical to configs/thesis/method3.yaml.
name: method3__no_ff
iterations: 50
arm: {m1: 0.6, m2: 0.6, l1: 1.0, l2: 1.0, payload: 0.0}
task: {center: [0.0, 1.2], side: 0.2, section_time: 1.0, direction: ccw}
sim: {dt: 0.001, control_period: 0.001}
controller:
  feedforward: false
  type: forward_cmac
  method: 3
  gain: 0.5
  alpha: 0.01
  model: nominal
output: {trace_iterations: [1, -1], trace_stride: 10}
