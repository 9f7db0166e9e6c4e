# Candidate explanation (docs/REPRODUCTION.md), hypothesis 'tc50ms': the controller sampled every 50 ms (zero-order hold) instead of 1 ms.
# Otherwise identical to configs/thesis/method3.yaml.
name: method3__tc50ms
iterations: 50
arm: {m1: 0.6, m2: 0.6, l1: 1.0, l2: 1.0, payload: 0.0}
task: {center: [0.0, 1.2], side: 0.2, section_time: 1.0, direction: ccw}
sim: {dt: 0.001, control_period: 0.05}
controller:
  type: forward_cmac
  method: 3
  gain: 0.5
  alpha: 0.01
  model: nominal
output: {trace_iterations: [1, -1], trace_stride: 10}
