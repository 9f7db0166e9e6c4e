// Slotine & Li (1987) adaptive controller (controller.type: slotine_li). With e1 = q − qd,
// e2 = q̇ − q̇d and Λ = λ I:
//
//   s = e2 + Λ e1,   q̇r = q̇d − Λ e1,   q̈r = q̈d − Λ e2        (so s = q̇ − q̇r)
//   τ = Y(q, q̇, q̇r, q̈r) θ̂ − K_D s                           (arm_regressor.hpp)
//   θ̂̇ = −Γ Yᵀ s,  Γ = diag(controller.adaptation)
//
// Closed loop, θ̃ = θ̂ − θ:  M ṡ + F s + K_D s = Y θ̃.  With V = ½ sᵀ M s + ½ θ̃ᵀ Γ⁻¹ θ̃ and
// Ṁ − 2F skew-symmetric (Property 3), V̇ = −sᵀ K_D s ≤ 0; s → 0 (Barbalat), hence e1, e2 → 0;
// θ̂ → θ only if the reference excites Y persistently.
//
// θ̂(0) = θ of the controller's model (controller.model: real | nominal), with the gravity
// parameters p4, p5 when that model has gravity. θ̂ advances by explicit Euler once per
// control period Tc, after the torque of the step is computed, and is then projected onto
// the box of parameter_projection.hpp (controller.param_floor), which contains θ when the
// model is within that factor, so the Lyapunov argument is kept.
#pragma once

#include <array>

#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/arm_regressor.hpp"
#include "fdcmac/control/controller.hpp"
#include "fdcmac/control/parameter_estimate.hpp"

namespace fdcmac {

struct SlotineLiParams {
  double lambda = 5.0;            // 1/s: Λ = λ I
  Vec2 kd = Vec2(20.0, 20.0);     // N·m·s/rad: diagonal of K_D
  std::array<double, 5> adaptation{};  // Γ diagonal (p1..p5; p4, p5 only with gravity)
  double param_floor = 0.2;       // projection box [f θ0, θ0/f]
  double control_period = 1e-3;   // s: Tc, the Euler step of θ̂
};

class SlotineLi final : public Controller {
 public:
  // Throws std::invalid_argument for non-positive λ, K_D, Tc, negative Γ or a bad floor.
  SlotineLi(const Arm& model, const SlotineLiParams& params);

  Vec2 compute(const ControlInput& in) override;

  void trace_columns(ColumnSink& out) const override;  // θ̂ after the step's update, s
  void lap_columns(ColumnSink& out) const override;  // θ̂ at lap end, projections
  void start_lap() override { estimate_.start_lap(); }
  std::optional<std::string> fault() const override;

  const ArmParameters& estimate() const { return estimate_.value(); }
  const Vec2& sliding_variable() const { return s_; }  // s of the last compute()

 private:
  SlotineLiParams params_;
  bool gravity_;
  ParameterEstimate estimate_;
  Vec2 s_ = Vec2::Zero();
  bool non_finite_torque_ = false;
};

}  // namespace fdcmac
