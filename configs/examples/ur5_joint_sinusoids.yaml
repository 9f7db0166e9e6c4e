# Joint sinusoids on the UR5 (configs/robots/ur5.urdf) with gravity: each of the six joints
# follows q_j(t) = offset_j + Σ A sin(2π f t + φ) about the UR "home" pose (0, −π/2, π/2, −π/2,
# −π/2, 0), one and two cycles per 12 s lap (f·period whole, so every lap repeats), the classic
# persistently exciting reference of adaptive control. The same schema as the two-link arm's
# `task.path: joint_sinusoids`, with one entry per joint of the arm; every joint stays within its
# URDF position limits (checked at load). Computed torque with the real model.
name: ur5_joint_sinusoids
iterations: 3
arm: {description: ../robots/ur5.urdf, payload: 0.5}
task:
  path: joint_sinusoids
  period: 12
  joints:
    - {offset: 0, terms: [{amplitude: 0.4, frequency: 0.08333333333333333}]}
    - {offset: -1.5708, terms: [{amplitude: 0.2, frequency: 0.08333333333333333, phase: 0.5}]}
    - {offset: 1.5708, terms: [{amplitude: 0.3, frequency: 0.16666666666666666}]}
    - {offset: -1.5708, terms: [{amplitude: 0.3, frequency: 0.08333333333333333, phase: 1.0}]}
    - {offset: -1.5708, terms: [{amplitude: 0.3, frequency: 0.16666666666666666, phase: 2.0}]}
    - {offset: 0, terms: [{amplitude: 0.5, frequency: 0.08333333333333333}, {amplitude: 0.1, frequency: 0.25}]}
plant: {gravity: 9.81}
sim: {dt: 0.001, control_period: 0.001}
controller: {type: computed_torque, gain: 20, model: real, feedforward: true}
output: {trace_iterations: [-1], trace_stride: 10}
