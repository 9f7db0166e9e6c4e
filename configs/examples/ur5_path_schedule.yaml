# A path schedule on the UR5 (configs/robots/ur5.urdf): lap 1 the thesis's square (SPEC §2) as in
# ur5_square.yaml, lap 2 a circle through the square's first corner (radius 0.1·√2 m, starting
# at rest at angle −3π/4, the corner (−0.1, −0.1)), lap 3 the square again. Every entry is placed
# by the one task.placement and solved by the arm's IK at load (reach, convergence, singularity
# and joint limits are checked for each entry there); nothing is reset at a switch: the state
# carries on and the controller keeps what it learned.
name: ur5_path_schedule
iterations: 3
arm: {description: ../robots/ur5.urdf, payload: 0.5}
task:
  path: square
  center: [0, 0]
  placement:
    origin: [-0.49, -0.11, 0.35]
    tool_orientation: [3.141592653589793, 0, 1.5707963267948966]
    start: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]
  path_schedule:
    - {from_iteration: 2, path: circle, center: [0, 0], radius: 0.14142135623730951, period: 12, start_angle: -2.356194490192345}
    - {from_iteration: 3, path: square}
plant: {gravity: 9.81}
sim: {dt: 0.001, control_period: 0.001}
controller: {type: computed_torque, gain: 200, model: real, feedforward: true}
output: {trace_iterations: [1, 2, 3], trace_stride: 100}
