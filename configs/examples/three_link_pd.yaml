# PD on an n-joint arm: the three-link planar arm (configs/robots/three_link_planar.urdf),
# horizontal, carrying a 0.3 kg payload the nominal model does not know. τ = −Kp e1 − Kv e2
# + M̂ q̈d (+ Ĝ, zero here) with per-joint gains, stiffest at the shoulder, which moves the most
# inertia. Shows what a fixed-gain law leaves: a tracking error that repeats lap after lap
# (compare three_link_computed_torque.yaml and three_link_slotine_li.yaml on the same task).
name: three_link_pd
iterations: 3
arm: {description: ../robots/three_link_planar.urdf, payload: 0.3}
joint_task: {from: [0.3, -0.8, 0.5], to: [1.2, -1.6, 1.1], dwell: 1.0}
controller: {type: pd, kp: [400, 200, 100], kv: [40, 20, 10], model: nominal, feedforward: true}
