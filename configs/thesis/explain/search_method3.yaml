# Hypothesis search (issue 16, docs/REPRODUCTION.md "Hypothesis search"), method 3 (C3, C5):
# feed-forward on/off × the model's m2 short by 0, 0.5 or 1 kg × control period 1, 10, 50 ms ×
# C_M's projection (pd [E8]; invertible, ch. 4.1 as printed; none) = 54 runs. The sign of C_F's
# supervision does not enter (γ4,5 = 0), nor method 1's β.
name: search_method3
iterations: 50
arm: {m1: 0.6, m2: 0.6, l1: 1.0, l2: 1.0, payload: 0.0}
task: {center: [0.0, 1.2], side: 0.2, section_time: 1.0, direction: ccw}
sim: {dt: 0.001, control_period: 0.001}
controller:
  type: forward_cmac
  method: 3
  gain: 0.5
  alpha: 0.01
  model: nominal
output: {trace_iterations: [1], trace_stride: 12000}  # one row: trace.csv is not stored
sweep:
  controller.feedforward: [true, false]
  arm.payload: [0, 0.5, 1]
  sim.control_period: [0.001, 0.01, 0.05]
  controller.projection: [pd, invertible, none]
