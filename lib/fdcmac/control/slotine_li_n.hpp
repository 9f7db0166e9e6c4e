// Slotine & Li (1987) on an n-joint arm from a robot description (issue 15), the two-link law of
// slotine_li.hpp per joint. With e1 = q − qd, e2 = q̇ − q̇d, Λ = λ I:
//
//   s = e2 + Λ e1,   q̇r = q̇d − Λ e1,   q̈r = q̈d − Λ e2
//   τ = Y(q, q̇, q̇r, q̈r) θ̂ − K_D s,    θ̂̇ = −Γ Yᵀ s
//
// Y is the numerically built regressor of the model's chain (UrdfArm::Regressor: 10 inertial
// parameters per segment, Y θ = M a + C v + G with the Christoffel C, so Ṁ − 2C is skew and
// V = ½ sᵀ M s + ½ θ̃ᵀ Γ⁻¹ θ̃ has V̇ = −sᵀ K_D s ≤ 0). θ̂(0) is the model's own parameter vector.
// θ̂ advances by explicit Euler once per control period, after the step's torque. Unlike the
// two-link law there is no projection box: most of the 10n parameters (first moments,
// products of inertia) have no sign, so a box [f θ0, θ0/f] has no meaning for them.
#pragma once

#include "fdcmac/control/controller.hpp"
#include "fdcmac/model/urdf_arm.hpp"

namespace fdcmac {

struct SlotineLiNParams {
  double lambda = 5.0;           // 1/s: Λ = λ I
  VecX kd;                       // N·m·s/rad: diagonal of K_D, one per joint
  VecX adaptation;               // Γ diagonal, one per parameter (≥ 0; 0 freezes it)
  double control_period = 1e-3;  // s: Tc, the Euler step of θ̂
};

class SlotineLiN final : public ControllerN {
 public:
  // θ̂(0) = theta0 (one entry per regressor parameter). Throws std::invalid_argument for
  // non-positive λ, K_D or Tc, a negative or non-finite Γ, or wrong sizes.
  SlotineLiN(UrdfArm::Regressor regressor, VecX theta0, const SlotineLiNParams& params);

  VecX compute(const ControlInputN& in) override;

  void trace_columns(ColumnSink& out) const override;  // s per joint
  void lap_columns(ColumnSink& out) const override;    // Σ m̂ at lap end
  std::optional<std::string> fault() const override;

  const VecX& estimate() const { return theta_; }
  const VecX& sliding_variable() const { return s_; }  // s of the last compute()
  const UrdfArm::Regressor& regressor() const { return regressor_; }

 private:
  UrdfArm::Regressor regressor_;
  VecX theta0_, theta_;
  SlotineLiNParams params_;
  VecX s_;
  bool non_finite_ = false;
};

}  // namespace fdcmac
