# Beyond the thesis, study (j): a 7-joint arm on a Cartesian path in a vertical plane under
# gravity (issue 26). The Franka Emika Panda (configs/robots/franka_panda.urdf, chain to the
# flange panda_link8) draws the thesis's 0.2 m square (6 s a lap: task.section_time 0.5) in the
# base frame's x–z plane, centred at the flange's position at the pose `start`, the flange
# holding its orientation there; the redundant IK (docs/config.md, task.placement) pulls the
# self-motion toward `start`. The flange carries a payload the nominal model (the description
# without it) does not know, 0, 1.5 or 3 kg; the controllers measure q and q̇ with seeded noise
# (as study (h)), 3 replicates (the CPU budget), the same noise for every controller.
# Controllers, all at gain 20 as study (i): computed torque with the nominal model; method 3 started from the model (study
# (g)'s priors recipe), the CMAC input domains given here (angles [−π, π] rad, rates [−1, 1]
# rad/s: the defaults when this study was made); ILC on computed torque, Γ = γ·M̂_jj (M̂'s
# diagonal at `start`: 0.671, 1.896, 1.119, 0.791, 0.0275, 0.0326, 0.00491 kg·m²) with
# γp = 2 /s², γd = 0.5 /s, δ = 0.2 s, Q Butterworth 1 Hz (study (i)'s choice); Slotine–Li with
# the closed-loop poles of computed torque at gain 20, (s + Λ)(s + K_D/M) = s² + 20s + 20:
# Λ = 1.06 /s, K_D = 18.94·M̂_jj. docs/BEYOND.md (j).
name: j_panda_cartesian
iterations: 8
arm: {description: ../robots/franka_panda.urdf, tip: panda_link8, payload: 0}
task:
  path: square
  center: [0, 0]
  side: 0.2
  section_time: 0.5
  placement:
    origin: [0.427177, 0, 0.620434]
    rotation: [1.5707963267948966, 0, 0]
    tool_orientation: [0, -3.141592653589793, 2.34159]
    start: [0, -0.4, 0, -2.0, 0, 1.6, 0.8]
    ik_tolerance: 1.0e-6
plant:
  gravity: 9.81
  sensor_noise: {q_std: 1.0e-4, dq_std: 1.0e-3}
sim: {dt: 0.001, control_period: 0.001}
controller:
  model: nominal
  gain: 20
  feedforward: true
  # method 3 (forward_cmac), the priors recipe of study (g), its input domains explicit
  method: 3
  cmac_m_prior: model
  cmac_f_prior: model
  beta: [0.05, 0.05, 0.05, 5000, 5000]
  nu: 0
  cmac_m:
    inputs: [q1, q2, q3, q4, q5, q6, q7, dq1, dq2, dq3, dq4, dq5, dq6, dq7]
    domain: {q1: [-3.141592653589793, 3.141592653589793], q2: [-3.141592653589793, 3.141592653589793],
             q3: [-3.141592653589793, 3.141592653589793], q4: [-3.141592653589793, 3.141592653589793],
             q5: [-3.141592653589793, 3.141592653589793], q6: [-3.141592653589793, 3.141592653589793],
             q7: [-3.141592653589793, 3.141592653589793], dq1: [-1, 1], dq2: [-1, 1], dq3: [-1, 1], dq4: [-1, 1],
             dq5: [-1, 1], dq6: [-1, 1], dq7: [-1, 1]}
  cmac_f:
    inputs: [q1, q2, q3, q4, q5, q6, q7]
    domain: {q1: [-3.141592653589793, 3.141592653589793], q2: [-3.141592653589793, 3.141592653589793],
             q3: [-3.141592653589793, 3.141592653589793], q4: [-3.141592653589793, 3.141592653589793],
             q5: [-3.141592653589793, 3.141592653589793], q6: [-3.141592653589793, 3.141592653589793],
             q7: [-3.141592653589793, 3.141592653589793]}
  # ILC: Γ = γ·M̂_jj, γp = 2 /s², γd = 0.5 /s
  learning_p: [1.34, 3.79, 2.24, 1.58, 0.055, 0.065, 0.0098]
  learning_d: [0.336, 0.948, 0.560, 0.396, 0.0137, 0.0163, 0.00245]
  learning_shift: 0.2
  q_filter: butterworth
  q_cutoff: 1
  # Slotine–Li: the poles of computed torque at gain 20
  lambda: 1.06
  kd: [12.7, 35.9, 21.2, 15.0, 0.52, 0.62, 0.093]
output: {trace_iterations: [1, -1], trace_stride: 50}
sweep:
  arm.payload: [0, 1.5, 3]
  controller.type: [computed_torque, forward_cmac, ilc, slotine_li]
  seed: {count: 3}
