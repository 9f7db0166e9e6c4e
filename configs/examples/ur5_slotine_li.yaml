# Slotine–Li on the six-joint UR5 (configs/robots/ur5.urdf) with gravity, carrying a 1 kg payload
# the nominal model does not know: θ̂ (70 inertial parameters: 10 for each of its 7 segments,
# the tool's included) starts at the nominal model's and adapts by θ̂̇ = −Γ Yᵀ s, Y built
# from the description by one Newton–Euler recursion in the inertial parameters. Shows the
# adaptive law on a vertical industrial arm; its step costs 64k instructions (callgrind,
# docs/performance.md; 1.55 M with the earlier 3 KDL RNE passes per parameter), one lap here.
# K_D per joint: K_D·Tc must stay well below 2·M_ii (M_66 is 2e-4 kg·m²: kd 20 on the wrist
# diverges in 4 ms), and the inertias adapt slowly for the same reason. Measured: max_pos_err_m
# 2.3 mm, mass_hat_total_kg 17.0 → 17.9 (the payload is 1 kg).
name: ur5_slotine_li
iterations: 1
arm: {description: ../robots/ur5.urdf, payload: 1.0}
joint_task: {from: [0.0, -1.2, 1.0, -1.4, -1.57, 0.0], to: [0.8, -1.6, 1.6, -0.9, -1.0, 0.6], dwell: 1.0}
plant: {gravity: 9.81}
sim: {dt: 0.001, control_period: 0.001}
controller: {type: slotine_li, model: nominal, lambda: 10, kd: [20, 20, 10, 2, 0.5, 0.02], link_adaptation: [10, 1, 0.01]}
output: {trace_iterations: [-1], trace_stride: 10}
