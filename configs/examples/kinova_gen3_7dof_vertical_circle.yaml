# A circle (0.1 m radius, 12 s lap) in a VERTICAL plane (the base frame's x-z
# plane: rotation [pi/2, 0, 0]) under gravity, for Kinova's Gen3 7-joint arm
# (configs/robots/kinova_gen3_7dof.urdf as published), centred at the tool's position at Kinova's
# "home" pose `start` (0, 15, 180, -130, 0, 55, 90 degrees), the tool holding its orientation
# there (`fdcmac describe ... --q` prints both). Seven joints: the redundant IK (closed-loop damped
# least squares, the self-motion pulled toward `start`; docs/architecture.md); computed torque
# with the real model. A circle rather than the thesis's square: the square's sides start and end
# with a jump of the acceleration, which the integrated redundant IK follows only to ~2e-8 m, more
# than ik_tolerance = 1e-10 m (it is refused at load, at t = 0.001 s).
name: kinova_gen3_7dof_vertical_circle
iterations: 3
arm: {description: ../robots/kinova_gen3_7dof.urdf, payload: 0.5}
task:
  path: circle
  center: [0, 0]
  radius: 0.1
  placement:
    origin: [0.456673, 0.00134355, 0.433729]
    rotation: [1.5707963267948966, 0, 0]
    tool_orientation: [1.5707963267948966, 0, 1.5707963267948966]
    start: [0, 0.2618, 3.1416, -2.2689, 0, 0.9599, 1.5708]
plant: {gravity: 9.81}
sim: {dt: 0.001, control_period: 0.001}
controller: {type: computed_torque, gain: 200, model: real, feedforward: true}
output: {trace_iterations: [-1], trace_stride: 10}
