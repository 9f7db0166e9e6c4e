# Beyond the thesis, study (h): iterative learning control against method 3 on the thesis's
# repeated square (issue 26). Both start from the nominal model (m1 = m2 = 0.6 kg, no payload)
# at gain 0.5 and learn lap by lap: method 3 its CMAC networks, ILC (docs/ilc.md) a feed-forward
# torque over the lap on top of computed torque with the nominal model at the same gain (its
# lap 1 is that computed-torque law alone). For 25 laps the arm is the nominal one; from lap 26
# it carries a payload the models do not know (the thesis's 0–2 kg, swept; 0 = no change), the
# whole lap. The controllers measure q and q̇ with seeded Gaussian noise (q: 1e-4 rad, q̇:
# 1e-3 rad/s, as study (e)), which ILC's D-term learns too; 20 replicates, each its own noise
# sequence, the same for both controllers (common random numbers, docs/seeds.md). docs/BEYOND.md.
name: h_ilc
iterations: 50
arm: {m1: 0.6, m2: 0.6, l1: 1.0, l2: 1.0, payload: 0.0}
task: {center: [0.0, 1.2], side: 0.2, section_time: 1.0, direction: ccw}
sim: {dt: 0.001, control_period: 0.001}
controller:
  method: 3
  model: nominal
  gain: 0.5
  feedback: computed_torque
  learning_p: 0.02
  learning_d: 0.3
  learning_shift: 0.5
  q_filter: butterworth
  q_cutoff: 1
plant:
  sensor_noise: {q_std: 1.0e-4, dq_std: 1.0e-3}
  payload_schedule: {mass: 0.0, pick_at: 0.0, drop_at: 0.99999, from_iteration: 26}
output: {trace_iterations: [1, -1], trace_stride: 10}
sweep:
  plant.payload_schedule.mass: [0, 0.5, 1, 1.5, 2]
  controller.type: [forward_cmac, ilc]
  seed: {count: 20}
