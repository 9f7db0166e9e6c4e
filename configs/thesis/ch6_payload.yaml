# Thesis ch. 6.2 (Figs 6.4, 6.5, claim C6): payload 0–2 kg added to the real m2 only [E6] —
# every model the controllers use keeps the nominal masses — for gains 0.5, 1 and 5, with the
# proposed controller (forward-dynamics CMAC, method 3, G1 = G2 = gain·I) and computed torque
# with the nominal model (Kp = Kv = gain·I); 50 laps each: 9 × 3 × 2 = 54 runs.
#   fdcmac run configs/thesis/ch6_payload.yaml     -> out/ch6_payload/sweep.csv + one dir per run
# On a cluster: docs/cluster.md (--shard K/N, then fdcmac merge out/ch6_payload).
name: ch6_payload
iterations: 50
arm: {m1: 0.6, m2: 0.6, l1: 1.0, l2: 1.0}
task: {center: [0.0, 1.2], side: 0.2, section_time: 1.0, direction: ccw}
sim: {dt: 0.001, control_period: 0.001}
controller:
  method: 3
  model: nominal
  feedforward: true
output: {trace_iterations: [1, -1], trace_stride: 10}
sweep:
  arm.payload: {from: 0, to: 2, step: 0.25}
  controller.gain: [0.5, 1, 5]
  controller.type: [forward_cmac, computed_torque]
