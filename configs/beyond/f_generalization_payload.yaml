# Beyond the thesis, study (f), (c): the same 50 laps of method 3 on the square, then 10 laps on
# the same square with a 1 kg payload the models do not know (carried the whole lap from lap 51):
# a change of the dynamics instead of the path, learning on or frozen after lap 50.
#   fdcmac run configs/beyond/f_generalization*.yaml --out results/beyond
name: f_generalization_payload
iterations: 60
task: {center: [0.0, 1.2], side: 0.2, section_time: 1.0, direction: ccw}
sim: {dt: 0.001, control_period: 0.001}
controller: {type: forward_cmac, method: 3, model: nominal, gain: 0.5, trained_fraction: true}
plant:
  payload_schedule: {mass: 1.0, pick_at: 0.0, drop_at: 0.99999, from_iteration: 51}
output: {trace_iterations: [1, -10, -1], trace_stride: 10}
sweep:
  controller.learning_until: [0, 50]
