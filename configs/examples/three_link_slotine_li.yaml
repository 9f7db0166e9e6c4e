# Slotine–Li on an n-joint arm: the three-link planar arm (configs/robots/three_link_planar.urdf)
# carrying a 1 kg payload the nominal model does not know, following a sum of sinusoids per joint
# (persistently exciting, whole cycles per 12 s lap). The regressor is built numerically from
# the description (10 inertial parameters per segment, UrdfArm::Regressor); θ̂ starts at the
# nominal model's parameters and adapts by θ̂̇ = −Γ Yᵀ s. Shows the tracking error falling lap by
# lap (measured: max_pos_err_m 39 mm in lap 1, 0.15 mm in lap 10). θ̂ need not reach θ: the 40
# parameters are not all identifiable on a horizontal planar arm (mass_hat_total_kg stays near
# the nominal), Slotine–Li only needs Y θ̂ to match Y θ along the path.
name: three_link_slotine_li
iterations: 10
arm: {description: ../robots/three_link_planar.urdf, payload: 1.0}
task:
  path: joint_sinusoids
  period: 12
  joints:
    - {offset: 0.7, terms: [{amplitude: 0.5, frequency: 0.08333333333333333}, {amplitude: 0.1, frequency: 0.25}]}
    - {offset: -1.2, terms: [{amplitude: 0.4, frequency: 0.08333333333333333, phase: 1.0}, {amplitude: 0.1, frequency: 0.3333333333333333}]}
    - {offset: 0.8, terms: [{amplitude: 0.3, frequency: 0.16666666666666666, phase: 0.5}, {amplitude: 0.1, frequency: 0.4166666666666667, phase: 2.0}]}
controller: {type: slotine_li, model: nominal, lambda: 5, kd: 20, link_adaptation: 10}
