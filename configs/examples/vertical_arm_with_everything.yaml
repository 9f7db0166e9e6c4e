# Every plant option at once (docs/config.md `plant`), on the thesis square with method 3: a
# vertical arm (gravity), joint friction, a band-limited random torque, sensor noise, torque
# limits, and a 0.5 kg payload picked up at the second corner and dropped at the fourth from lap
# 3 on. The controller's model knows gravity but not the payload, the friction or the rest.
# Method 3 does not hold this arm up: the run ends with status `failed` (its last lap about 2.8 m
# RMS off the square, above sim.fail_error, half the 2 m reach; docs/outputs.md "Status").
#   fdcmac run configs/examples/vertical_arm_with_everything.yaml
#   fdcmac run configs/examples/vertical_arm_with_everything.yaml --set controller.type=slotine_li
name: vertical_arm_with_everything
iterations: 20
task: {center: [0.0, 1.2], side: 0.2, section_time: 1.0, direction: ccw}
sim: {dt: 0.001, control_period: 0.001}
plant:
  gravity: 9.81
  friction: {viscous: 0.05, coulomb: 0.02, smoothing: 0.01}
  disturbance: {type: random, std: 0.01, bandwidth: 2, components: 32, seed: 7}
  sensor_noise: {q_std: 1.0e-5, dq_std: 1.0e-4, seed: 7}
  torque_limit: [30, 15]
  payload_schedule: {mass: 0.5, pick_at: 0.25, drop_at: 0.75, from_iteration: 3}
controller:
  type: forward_cmac
  method: 3
  model: nominal
  gain: 5
output: {trace_iterations: [1, 3, -1], trace_stride: 10}
