# Thesis ch. 6.1 (Figs 6.1–6.3, claims C4, C5): the proposed controller (forward-dynamics CMAC,
# method 3, G1 = G2 = 0.5·I) against computed torque with the real model (the plant's true
# masses) at Kp = Kv = 0.5·I and 5·I; 50 laps of the 20 cm square, no payload.
#   fdcmac run configs/thesis/ch6_compare.yaml     -> out/ch6_compare/sweep.csv + one dir per run
# The three runs are a zip (paired element by element), not a product (docs/sweeps.md).
# controller.method only affects forward_cmac; controller.model only computed torque here
# (with no payload the real and nominal models coincide).
name: ch6_compare
iterations: 50
arm: {m1: 0.6, m2: 0.6, l1: 1.0, l2: 1.0, payload: 0.0}
task: {center: [0.0, 1.2], side: 0.2, section_time: 1.0, direction: ccw}
sim: {dt: 0.001, control_period: 0.001}
controller:
  method: 3
  feedforward: true
output: {trace_iterations: [1, -1], trace_stride: 10}
sweep:
  zip:
    controller.type: [forward_cmac, computed_torque, computed_torque]
    controller.model: [real, real, real]
    controller.gain: [0.5, 0.5, 5]
