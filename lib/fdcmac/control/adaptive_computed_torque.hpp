// Craig–Hsu–Sastry adaptive computed torque (controller.type: adaptive_ct; thesis ch. 2.3,
// eq. 2.3.0.12–13, ref. [2]). With e1 = q − qd, e2 = q̇ − q̇d, Kp = Kv = k I (controller.gain)
// and M̂, F̂, Ĝ built from the estimate θ̂ (arm_regressor.hpp):
//
//   u = q̈d − Kv e2 − Kp e1,   τ = M̂(q) u + F̂(q, q̇) q̇ + Ĝ(q) = Y(q, q̇, q̇, u) θ̂
//
// Error equation. The plant M q̈ + F q̇ + G = τ gives M̂ (q̈ − u) = −[(M − M̂) q̈ + (F − F̂) q̇
// + (G − Ĝ)] = −W (θ − θ̂) with W(q, q̇, q̈) = Y(q, q̇, q̇, q̈), and q̈ − u = ë + Kv ė + Kp e, so
//
//   ë + Kv ė + Kp e = M̂⁻¹(q) W(q, q̇, q̈) (θ̂ − θ)      (e = e1; eq. 2.3.0.13 with Θ = θ − θ̂)
//
// Update, filtered error E1 = e2 + ψ e1 (controller.psi):
//
//   θ̂̇ = −Γ Wᵀ M̂⁻¹ E1,   then projection onto the box B of parameter_projection.hpp.
//
// Lyapunov argument. With x = [e; ė], ẋ = A x + B M̂⁻¹W φ (φ = θ̂ − θ, A = [[0, I], [−Kp, −Kv]],
// B = [0; I]) and E1 = C x, C = [ψI, I]: C(sI − A)⁻¹B = (s + ψ)/(s² + k s + k) per joint is
// strictly positive real iff 0 < ψ < Kv = k, so by Kalman–Yakubovich P = Pᵀ > 0 exists with
// AᵀP + PA = −Q < 0, PB = Cᵀ. V = xᵀPx + φᵀΓ⁻¹φ then has V̇ = −xᵀQx + 2φᵀ(WᵀM̂⁻¹E1 + Γ⁻¹θ̂̇)
// = −xᵀQx ≤ 0 (the projection, which contains θ, only makes V̇ smaller); M̂⁻¹ bounded by B.
//
// Craig et al. assume q̈ is measured; this controller sees only q, q̇, so it uses the backward
// difference q̈ ≈ (q̇_k − q̇_{k−1}) / Tc over the control period, a practical substitute with an
// O(Tc) error (the mean acceleration of the previous period under the previous held torque).
// The first step, which has no previous q̇, does not adapt. θ̂ advances by explicit Euler at Tc
// after the step's torque is computed. With θ̂(0) = θ (controller.model: real) the first torque
// is exactly the computed torque law (computed_torque.hpp).
#pragma once

#include <array>
#include <cstdint>

#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/arm_regressor.hpp"
#include "fdcmac/control/controller.hpp"
#include "fdcmac/control/parameter_estimate.hpp"

namespace fdcmac {

struct AdaptiveComputedTorqueParams {
  double gain = 0.5;                   // k: Kp = k I (1/s²), Kv = k I (1/s)
  double psi = 0.25;                   // 1/s, 0 < ψ < k
  bool feedforward = true;             // include q̈d in u
  std::array<double, 5> adaptation{};  // Γ diagonal (p1..p5; p4, p5 only with gravity)
  double param_floor = 0.2;            // projection box [f θ0, θ0/f]
  double control_period = 1e-3;        // s: Tc, the Euler step and the q̈ difference
};

class AdaptiveComputedTorque final : public Controller {
 public:
  // Throws std::invalid_argument for gain ≤ 0, ψ outside (0, gain), Tc ≤ 0, negative Γ or a
  // bad floor.
  AdaptiveComputedTorque(const Arm& model, const AdaptiveComputedTorqueParams& params);

  Vec2 compute(const ControlInput& in) override;

  void trace_columns(ColumnSink& out) const override;  // θ̂ after the step's update
  void lap_columns(ColumnSink& out) const override;  // θ̂ at lap end, projections
  void start_lap() override { estimate_.start_lap(); }
  std::optional<std::string> fault() const override;

  const ArmParameters& estimate() const { return estimate_.value(); }
  const ParameterProjection& projection() const { return estimate_.projection(); }

 private:
  AdaptiveComputedTorqueParams params_;
  bool gravity_;
  ParameterEstimate estimate_;
  Vec2 dq_prev_ = Vec2::Zero();
  bool has_prev_ = false;
  Vec2 ddq_est_ = Vec2::Zero();
  Vec2 E1_ = Vec2::Zero();
  bool non_finite_torque_ = false;
};

}  // namespace fdcmac
