# The UR5 (configs/robots/ur5.urdf, Universal Robots' published parameters) with gravity,
# computed torque with the real model: every joint swings between two poses and back each
# 12 s lap (min-jerk). The n-joint pipeline runs because arm.description is given (issue 15).
name: ur5_computed_torque
iterations: 3
arm: {description: ../robots/ur5.urdf, payload: 0.5}
joint_task: {from: [0.0, -1.2, 1.0, -1.4, -1.57, 0.0], to: [0.8, -1.6, 1.6, -0.9, -1.0, 0.6], dwell: 1.0}
plant: {gravity: 9.81}
sim: {dt: 0.001, control_period: 0.001}
controller: {type: computed_torque, gain: 20, model: real, feedforward: true}
output: {trace_iterations: [-1], trace_stride: 10}
