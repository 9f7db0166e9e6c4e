# Hypothesis search (issue 16, docs/REPRODUCTION.md "Hypothesis search"), method 1 (C1, C3):
# feed-forward × mass error (0, 0.5, 1 kg) × control period (1, 10, 50 ms) × C_M's projection
# (pd [E8]; invertible, ch. 4.1 as printed; none) × β over a decade upward from Table 4.1
# (×1, ×√10, ×10: ch. 8.1 says method 1 was stable "only with very slow updates of the CMAC
# weights") = 162 runs. ν stays at Table 4.1's 0.5.
name: search_method1
iterations: 50
arm: {m1: 0.6, m2: 0.6, l1: 1.0, l2: 1.0, payload: 0.0}
task: {center: [0.0, 1.2], side: 0.2, section_time: 1.0, direction: ccw}
sim: {dt: 0.001, control_period: 0.001}
controller:
  type: forward_cmac
  method: 1
  gain: 0.5
  alpha: 0.01
  model: nominal
output: {trace_iterations: [1], trace_stride: 12000}  # one row: trace.csv is not stored
sweep:
  controller.feedforward: [true, false]
  arm.payload: [0, 0.5, 1]
  sim.control_period: [0.001, 0.01, 0.05]
  controller.projection: [pd, invertible, none]
  controller.beta: [[0.5, 0.5, 0.5, 1, 1], [1.581, 1.581, 1.581, 3.162, 3.162], [5, 5, 5, 10, 10]]
