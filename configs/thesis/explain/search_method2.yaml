# Hypothesis search (issue 16, docs/REPRODUCTION.md "Hypothesis search"), method 2 (C2, C3):
# feed-forward × mass error (0, 0.5, 1 kg) × control period (1, 10, 50 ms) × C_M's projection
# (pd, invertible, none) × C_F's supervision (corrected; the printed sign, the printed target
# of eq. 5.2.0.4–5 [E3]) = 162 runs.
name: search_method2
iterations: 50
arm: {m1: 0.6, m2: 0.6, l1: 1.0, l2: 1.0, payload: 0.0}
task: {center: [0.0, 1.2], side: 0.2, section_time: 1.0, direction: ccw}
sim: {dt: 0.001, control_period: 0.001}
controller:
  type: forward_cmac
  method: 2
  gain: 0.5
  alpha: 0.01
  model: nominal
output: {trace_iterations: [1], trace_stride: 12000}  # one row: trace.csv is not stored
sweep:
  controller.feedforward: [true, false]
  arm.payload: [0, 0.5, 1]
  sim.control_period: [0.001, 0.01, 0.05]
  controller.projection: [pd, invertible, none]
  controller.cmac_f_supervision: [corrected, printed_sign, printed_target]
