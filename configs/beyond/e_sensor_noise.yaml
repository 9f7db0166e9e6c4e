# Beyond the thesis, study (e): sensor noise, with a 1 kg payload on m2 that the models do not
# know (ch. 6.2's set-up), so that there is something to learn. The controller measures q and q̇
# with seeded Gaussian noise (q: 1e-4 rad throughout; q̇: swept from none to 0.03 rad/s); the
# recorded errors are those of the true state. The networks learn from the noisy error z, which is where a
# deadzone on ‖z‖ is meant to help: the robust variant here is method 3 with a deadzone of 0.01
# on C_F, the size of the noise in z at q̇ noise 0.01 rad/s (with the payload, ‖z‖ is a few
# 1e-2 in late laps; on the payload-free thesis path about 2.7e-3, docs/cmac.md §8). Other
# controllers as in a1_friction.yaml. Every point is run for 20 replicates (issue 14), each with its
# own noise sequence, the same for every controller and noise level (common random numbers;
# docs/seeds.md). docs/BEYOND.md.
name: e_sensor_noise
iterations: 50
arm: {m1: 0.6, m2: 0.6, l1: 1.0, l2: 1.0, payload: 1.0}
task: {center: [0.0, 1.2], side: 0.2, section_time: 1.0, direction: ccw}
sim: {dt: 0.001, control_period: 0.001}
controller:
  method: 3
  model: nominal
  gain: 0.5
  # Slotine–Li matched to computed torque at gain 5 (see a1_friction.yaml).
  lambda: 1.38
  kd: [4.8, 2.2]
plant:
  sensor_noise: {q_std: 1.0e-4, dq_std: 1.0e-3}
output: {trace_iterations: [1, -1], trace_stride: 10}
sweep:
  plant.sensor_noise.dq_std: [0, 0.001, 0.003, 0.01, 0.03]
  zip:
    controller.type: [forward_cmac, forward_cmac, forward_cmac, computed_torque, computed_torque, slotine_li]
    controller.gain: [0.5, 5, 0.5, 0.5, 5, 0.5]
    controller.cmac_f.deadzone: [0, 0, 0.01, 0, 0, 0]
  seed: {count: 20}
