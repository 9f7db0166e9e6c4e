# Thesis ch. 6.1 (Figs 6.1–6.3): computed torque with the real model (the plant's true
# masses), Kp = Kv = 5·I, 50 laps of the 20 cm square. Every key not given takes its
# SPEC default (docs/config.md).
name: ct_real_k5
iterations: 50
arm: {m1: 0.6, m2: 0.6, l1: 1.0, l2: 1.0, payload: 0.0}
task: {center: [0.0, 1.2], side: 0.2, section_time: 1.0, direction: ccw}
sim: {dt: 0.001, control_period: 0.001}
controller:
  type: computed_torque
  gain: 5
  model: real
  feedforward: true
output: {trace_iterations: [1, -1], trace_stride: 10}
