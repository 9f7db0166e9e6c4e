# Hypothesis search (issue 16, docs/REPRODUCTION.md "Hypothesis search"), computed torque at
# the thesis's two gains (C4, C5): every combination of the assumptions that can move it —
# q̈d feed-forward on/off, the model's m2 short by 0, 0.5 or 1 kg (plant payload, nominal
# model), control period 1, 10 or 50 ms. 2 × 2 × 3 × 3 = 36 runs. With feed-forward, no mass
# error and 1 ms these are configs/thesis/ct_real_k0.5.yaml and ct_real_k5.yaml.
# The small files only are stored (no trace); scripts/claims.py evaluates C1–C6 on them.
name: search_ct
iterations: 50
arm: {m1: 0.6, m2: 0.6, l1: 1.0, l2: 1.0, payload: 0.0}
task: {center: [0.0, 1.2], side: 0.2, section_time: 1.0, direction: ccw}
sim: {dt: 0.001, control_period: 0.001}
controller:
  type: computed_torque
  gain: 0.5
  model: nominal
  feedforward: true
output: {trace_iterations: [1], trace_stride: 12000}  # one row: trace.csv is not stored
sweep:
  controller.gain: [0.5, 5]
  controller.feedforward: [true, false]
  arm.payload: [0, 0.5, 1]
  sim.control_period: [0.001, 0.01, 0.05]
