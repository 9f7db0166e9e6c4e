# Universal Robots UR5 as ROS-Industrial publishes it (configs/robots/ur5_ros_industrial.urdf;
# its wrist inertias differ from configs/robots/ur5.urdf's) with gravity:
# computed torque with the real model, every joint swinging between two poses inside the
# description's position limits (every joint limited to [-2π, 2π]) and back each 12 s lap (min-jerk). The chain is the
# description's single root-to-tip path, world
# to ee_link (no arm.base or arm.tip needed).
name: ur5_ros_industrial_computed_torque
iterations: 3
arm: {description: ../robots/ur5_ros_industrial.urdf, payload: 0.5}
joint_task: {from: [0.0, -1.2, 1.0, -1.4, -1.57, 0.0], to: [0.8, -1.6, 1.6, -0.9, -1.0, 0.6], dwell: 1.0}
plant: {gravity: 9.81}
sim: {dt: 0.001, control_period: 0.001}
controller: {type: computed_torque, gain: 20, model: real, feedforward: true}
output: {trace_iterations: [-1], trace_stride: 10}
