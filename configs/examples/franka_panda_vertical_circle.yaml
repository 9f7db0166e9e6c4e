# A circle (0.1 m radius, 12 s lap) in a VERTICAL plane (the base frame's x-z
# plane: rotation [pi/2, 0, 0]) under gravity, for the Franka Emika Panda
# (configs/robots/franka_panda.urdf, chain to the flange panda_link8), centred at the flange's
# position at the Panda's "ready" pose `start`, the flange pointing down there (roll pi, yaw -pi/4;
# `fdcmac describe ... --q` prints both). Seven joints: the redundant IK (closed-loop damped
# least squares, the self-motion pulled toward `start`; docs/architecture.md); computed torque
# with the real model. A circle rather than the thesis's square: the square's sides start and end
# with a jump of the acceleration, which the integrated redundant IK follows only to ~2e-8 m, more
# than ik_tolerance = 1e-10 m (it is refused at load, at t = 0.001 s).
name: franka_panda_vertical_circle
iterations: 3
arm: {description: ../robots/franka_panda.urdf, tip: panda_link8, payload: 0.5}
task:
  path: circle
  center: [0, 0]
  radius: 0.1
  placement:
    origin: [0.306891, 0, 0.590282]
    rotation: [1.5707963267948966, 0, 0]
    tool_orientation: [3.141592653589793, 0, -0.7853981633974483]
    start: [0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966, 0.7853981633974483]
plant: {gravity: 9.81}
sim: {dt: 0.001, control_period: 0.001}
controller: {type: computed_torque, gain: 200, model: real, feedforward: true}
output: {trace_iterations: [-1], trace_stride: 10}
