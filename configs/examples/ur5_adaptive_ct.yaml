# Adaptive computed torque (Craig–Hsu–Sastry) on the six-joint UR5 (configs/robots/ur5.urdf)
# with gravity, carrying a 1 kg payload the nominal model does not know: θ̂ (70 inertial
# parameters: 10 for each of its 7 segments) starts at the nominal model's; τ = Y(q, q̇, q̇, u) θ̂
# with u = q̈d − k ė − k e, and θ̂̇ = −Γ Wᵀ M̂⁻¹ E1, W = Y(q, q̇, q̇, q̈) at the backward-difference
# q̈, M̂ from the regressor of θ̂ (control/adaptive_computed_torque.hpp). One lap.
# Only the masses adapt (link_adaptation [1, 0, 0]): the payload is a point mass at the tool
# frame's origin, so of the true θ only the tool segment's mass differs; and a chain has no
# projection, so with the first moments or inertias adapting too (Γ 0.1 for m·c) the wrist's
# small inertias (M_66 ~ 2e-4 kg·m², M̂⁻¹ large) make M̂ indefinite within 5 ms and the run stops.
# Kp = Kv = gain puts one closed-loop pole near −1 rad/s, so the unknown payload costs much.
# Measured: Γ = 0: rms q err worst 0.32 rad (joint 5), max pos err 0.13 m; adapted: 9.4e-3 rad,
# 13 mm, mass_hat_total_kg 17.0 → 18.18 (the payload is 1 kg).
name: ur5_adaptive_ct
iterations: 1
arm: {description: ../robots/ur5.urdf, payload: 1.0}
joint_task: {from: [0.0, -1.2, 1.0, -1.4, -1.57, 0.0], to: [0.8, -1.6, 1.6, -0.9, -1.0, 0.6], dwell: 1.0}
plant: {gravity: 9.81}
sim: {dt: 0.001, control_period: 0.001}
controller: {type: adaptive_ct, model: nominal, gain: 25, psi: 5, link_adaptation: [1, 0, 0]}
output: {trace_iterations: [-1], trace_stride: 10}
