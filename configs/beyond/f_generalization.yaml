# Beyond the thesis, study (f): does what method 3 learned on the square carry over to a path it
# has not seen? 50 laps on the 20 cm square (the thesis's method 3, nominal model, gain 0.5), then
# 10 laps on a new path with the same networks — learning on, or frozen after lap 50
# (controller.learning_until) — without resetting anything. The new paths have the square's 12 s
# lap and start at rest where the square stops, its first corner (-0.1, 1.1) (rest_to_rest timing):
# the circle through the four corners (radius 0.1·√2 about the centre, from angle -3π/4), the
# figure-eight (lemniscate of Gerono, half-width 0.1 m) about the middle of the bottom side, from its
# left tip, and a seeded random closed minimum-jerk path (the corner, then 6 points in the 0.1 m
# disk). f_generalization_scratch.yaml runs the same paths from scratch and with computed torque;
# f_generalization_payload.yaml changes the dynamics instead of the path (1 kg from lap 51).
# cmac_m_trained_fraction says how much of the new path's C_M cells the square trained; the frozen
# runs' lap 51 rms_cmac_m_err is ‖Ĉ_M − M⁻¹‖ on the new path before any learning there.
#   fdcmac run configs/beyond/f_generalization*.yaml --out results/beyond
name: f_generalization
iterations: 60
task: {center: [0.0, 1.2], side: 0.2, section_time: 1.0, direction: ccw}
sim: {dt: 0.001, control_period: 0.001}
controller: {type: forward_cmac, method: 3, model: nominal, gain: 0.5, trained_fraction: true}
output: {trace_iterations: [1, -10, -1], trace_stride: 10}
sweep:
  task.path_schedule:
    - [{from_iteration: 51, path: circle, radius: 0.1414213562373095, start_angle: -2.356194490192345}]
    - [{from_iteration: 51, path: figure_eight, center: [0, 1.1], start_angle: -1.5707963267948966}]
    - [{from_iteration: 51, path: random, seed: 1, start: [-0.1, 1.1]}]
  controller.learning_until: [0, 50]
