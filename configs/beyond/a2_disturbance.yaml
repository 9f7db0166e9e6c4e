# Beyond the thesis, study (a2): an external random torque (band-limited to 2 Hz, seeded) on top of
# fixed joint friction (viscous 0.05 N·m·s/rad, Coulomb 0.02 N·m). The disturbance is a function
# of time, not of the state: no network can learn it, feedback must reject it. The sweep scales its
# standard deviation from none to about the size of the torque the square needs (0.07 N·m RMS on
# joint 1). Controllers as in a1_friction.yaml. Every point is run for 20 replicates (issue 14): each
# replicate its own realisation of the disturbance (frequencies and phases from the seed stream of
# replicate k, docs/seeds.md), the same for every controller and std (common random numbers), so
# controllers are compared paired over replicates. docs/BEYOND.md.
name: a2_disturbance
iterations: 50
task: {center: [0.0, 1.2], side: 0.2, section_time: 1.0, direction: ccw}
sim: {dt: 0.001, control_period: 0.001}
controller:
  method: 3
  model: nominal
  gain: 0.5
  # Slotine–Li matched to computed torque at gain 5: (s + Λ)(s + K_D/M) = s² + 5s + 5 gives
  # Λ = 1.38 /s and K_D/M = 3.62 /s, with M the diagonal of the nominal M on the square (1.33, 0.6 kg·m²).
  lambda: 1.38
  kd: [4.8, 2.2]
plant:
  friction: {viscous: 0.05, coulomb: 0.02, smoothing: 0.01}
  disturbance: {type: random, std: 0.01, bandwidth: 2}
output: {trace_iterations: [1, -1], trace_stride: 10}
sweep:
  plant.disturbance.std: [0, 0.005, 0.01, 0.02, 0.04, 0.08]
  zip:
    controller.type: [forward_cmac, forward_cmac, forward_cmac, computed_torque, computed_torque, slotine_li]
    controller.gain: [0.5, 5, 0.5, 0.5, 5, 0.5]
    controller.cmac_f.e_modification: [0, 0, 1, 0, 0, 0]
  seed: {count: 20}
