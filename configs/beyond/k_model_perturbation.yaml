# Beyond the thesis, study (k): model error on the two-link arm (issue 26). The controllers'
# nominal model has each of m1, m2, l1, l2 scaled by its own seeded random factor within ±10 % or
# ±20 % (`perturbation`, uniform; 20 seeds, the same factors for both controllers); the plant is
# the thesis's arm with no payload, so the perturbation is the only model error. Method 3 against
# computed torque with the perturbed nominal model, both at the thesis's gains 0.5 and 5, 50 laps
# of the square. No sensor noise: each replicate differs only in its model. docs/BEYOND.md.
name: k_model_perturbation
iterations: 50
arm: {m1: 0.6, m2: 0.6, l1: 1.0, l2: 1.0, payload: 0.0}
task: {center: [0.0, 1.2], side: 0.2, section_time: 1.0, direction: ccw}
sim: {dt: 0.001, control_period: 0.001}
controller: {method: 3, model: nominal, gain: 0.5}
perturbation: {fraction: 0.1, target: model, distribution: uniform}
output: {trace_iterations: [1, -1], trace_stride: 10}
sweep:
  perturbation.fraction: [0.1, 0.2]
  controller.type: [forward_cmac, computed_torque]
  controller.gain: [0.5, 5]
  seed: {count: 20}
