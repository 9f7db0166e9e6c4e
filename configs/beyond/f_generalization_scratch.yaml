# Beyond the thesis, study (f), the references for f_generalization.yaml: the same three new
# paths from the first lap, 10 laps, with (a) method 3's networks trained on them from scratch
# and (b) computed torque with the nominal model at the same gain 0.5.
#   fdcmac run configs/beyond/f_generalization*.yaml --out results/beyond
name: f_generalization_scratch
iterations: 10
task: {path: circle, radius: 0.1414213562373095, start_angle: -2.356194490192345}
sim: {dt: 0.001, control_period: 0.001}
controller: {method: 3, model: nominal, gain: 0.5, trained_fraction: true}
output: {trace_iterations: [1, -1], trace_stride: 10}
sweep:
  task:
    - {path: circle, radius: 0.1414213562373095, start_angle: -2.356194490192345}
    - {path: figure_eight, center: [0, 1.1], start_angle: -1.5707963267948966}
    - {path: random, seed: 1, start: [-0.1, 1.1]}
  controller.type: [forward_cmac, computed_torque]
