# Thesis ch. 5 method 1: state error trains both networks (C1).
# Table 4.1 preset (beta, nu, gamma), G1 = G2 = 0.5·I, alpha = 0.01, Q = I, 50 laps.
# The CMAC sizes are this project's choice, the same for all three methods
# (docs/cmac-sizing.md); the thesis does not give them.
name: method1
iterations: 50
arm: {m1: 0.6, m2: 0.6, l1: 1.0, l2: 1.0, payload: 0.0}
task: {center: [0.0, 1.2], side: 0.2, section_time: 1.0, direction: ccw}
sim: {dt: 0.001, control_period: 0.001}
controller:
  type: forward_cmac
  method: 1
  gain: 0.5
  alpha: 0.01
  model: nominal
output: {trace_iterations: [1, -1], trace_stride: 10}
