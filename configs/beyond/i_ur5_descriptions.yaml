# Beyond the thesis, study (i): model error between two published descriptions of one arm
# (issue 26). The plant is the UR5 as ROS-Industrial publishes it (configs/robots/
# ur5_ros_industrial.urdf); every controller's nominal model is the UR5 of Universal Robots' DH
# table (configs/robots/ur5.urdf: the same masses and kinematics, other centres of mass, solid-
# cylinder inertias): M̂'s wrist entries are 14–90× too small (M_44 0.018 against 0.24 kg·m²,
# M_66 0.00019 against 0.017 at the lap's start) and Ĝ there off by 3 %, 7 % and 1.3 N·m on
# joints 2, 3 and 4. On top: a payload at the tool the models do not know (0–2 kg, swept), joint
# friction (viscous and Coulomb, smoothed), and seeded sensor noise on q and q̇ (as study (h));
# 20 replicates, each its own noise sequence, the same for every controller. The lap is g_ur5's
# joint-space swing (6 s). Controllers, all at gain 20 (Kp = Kv = 20 in M̂'s units; in a trial
# computed torque was 0.36 m off at gain 5): computed torque with the nominal model; method 3
# started from the model (the priors recipe of study (g): cmac_m_prior and cmac_f_prior model,
# C_F over the joint angles, β_F = 5000, ν = 0);
# ILC (docs/ilc.md) on computed torque at the same gain, its learning gains Γ = γ·M̂_jj (the
# nominal model's diagonal at the lap's start: 1.547, 2.845, 0.698, 0.01755, 0.003397,
# 0.0001903 kg·m²) with γp = 2 /s², γd = 0.5 /s, δ = 0.2 s, Q Butterworth 1 Hz, which meet the
# monotone-convergence condition for the linearised loop s² + 20s + 20 over M̂_jj/M_jj ∈ [0.01, 2];
# Slotine–Li with the closed-loop poles of computed torque at gain 20 (as study (a1)),
# (s + Λ)(s + K_D/M) = s² + 20s + 20: Λ = 1.06 /s, K_D = 18.94·M̂_jj, and the adaptation gains of
# configs/examples/ur5_slotine_li.yaml. 6 laps (the CPU budget: docs/BEYOND.md (i)).
name: i_ur5_descriptions
iterations: 6
arm: {description: ../robots/ur5_ros_industrial.urdf, payload: 0}
model: {description: ../robots/ur5.urdf}
joint_task: {from: [0.0, -1.2, 1.0, -1.4, -1.57, 0.0], to: [0.8, -1.6, 1.6, -0.9, -1.0, 0.6], dwell: 1.0}
task: {section_time: 0.5}
plant:
  gravity: 9.81
  friction: {viscous: [0.5, 0.5, 0.3, 0.05, 0.05, 0.02], coulomb: [1.0, 1.0, 0.5, 0.1, 0.1, 0.05], smoothing: 0.01}
  sensor_noise: {q_std: 1.0e-4, dq_std: 1.0e-3}
sim: {dt: 0.001, control_period: 0.001}
controller:
  model: nominal
  gain: 20
  feedforward: true
  # method 3 (forward_cmac), the priors recipe of study (g)
  method: 3
  cmac_m_prior: model
  cmac_f_prior: model
  beta: [0.05, 0.05, 0.05, 5000, 5000]
  nu: 0
  cmac_f: {inputs: [q1, q2, q3, q4, q5, q6]}
  # ILC: Γ = γ·M̂_jj, γp = 2 /s², γd = 0.5 /s
  learning_p: [3.09, 5.69, 1.40, 0.0351, 0.00679, 0.00038]
  learning_d: [0.77, 1.42, 0.35, 0.0088, 0.0017, 0.000095]
  learning_shift: 0.2
  q_filter: butterworth
  q_cutoff: 1
  # Slotine–Li: the poles of computed torque at gain 20; Γ of configs/examples/ur5_slotine_li.yaml
  lambda: 1.06
  kd: [29.3, 53.9, 13.2, 0.332, 0.0643, 0.0036]
  link_adaptation: [10, 1, 0.01]
output: {trace_iterations: [1, -1], trace_stride: 50}
sweep:
  arm.payload: [0, 1, 2]
  controller.type: [computed_torque, forward_cmac, ilc, slotine_li]
  seed: {count: 20}
