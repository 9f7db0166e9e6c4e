// Slotine & Li (1987) adaptive controller (controller.type: slotine_li) on every arm model type
// (model/arm_model.hpp). With e1 = q − qd, e2 = q̇ − q̇d and Λ = λ I:
//
//   s = e2 + Λ e1,   q̇r = q̇d − Λ e1,   q̈r = q̈d − Λ e2        (so s = q̇ − q̇r)
//   τ = Y(q, q̇, q̇r, q̈r) θ̂ − K_D s
//   θ̂̇ = −Γ Yᵀ s
//
// Y is the model's regressor (ArmTraits::Regressor): on the two-link arm the closed form of
// model/arm_regressor.hpp, θ = p1 … p3 (p4, p5 with gravity); on a chain from a robot description
// the numerically built one of model/arm_regressor_chain.hpp, θ = 10 inertial parameters per
// segment, Y θ = M a + C v + G with the Christoffel C.
//
// Closed loop, θ̃ = θ̂ − θ:  M ṡ + C s + K_D s = Y θ̃.  With V = ½ sᵀ M s + ½ θ̃ᵀ Γ⁻¹ θ̃ and
// Ṁ − 2C skew-symmetric (Property 3), V̇ = −sᵀ K_D s ≤ 0; s → 0 (Barbalat), hence e1, e2 → 0;
// θ̂ → θ only if the reference excites Y persistently.
//
// θ̂(0) = θ of the controller's model (controller.model: real | nominal). θ̂ advances by
// explicit Euler once per control period Tc, after the torque of the step is computed, and is
// then projected (ArmTraits::Projection): on the two-link arm onto the box of
// parameter_projection.hpp (controller.param_floor), which contains θ when the model is within
// that factor, so the Lyapunov argument is kept; a chain has no projection (most of its 10n
// parameters, first moments and products of inertia, have no sign, so a box has no meaning).
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "fdcmac/control/controller.hpp"
#include "fdcmac/control/joint_gains.hpp"
#include "fdcmac/control/parameter_estimate.hpp"
#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/arm_dynamics.hpp"

namespace fdcmac {

// The law's gains over the model type's Γ, projection and Tc (ParameterAdaptationT).
template <class Model>
struct SlotineLiParamsT : ParameterAdaptationT<Model> {
  double lambda = 5.0;  // 1/s: Λ = λ I
  // N·m·s/rad: diagonal of K_D, one per joint (20, 20 on the two-link arm; a chain's sized by its config)
  ArmVec<Model> kd = ArmVec<Model>::Constant(ArmTraits<Model>::kJoints == Eigen::Dynamic ? 0 : ArmTraits<Model>::kJoints, 20.0);

  // Throws std::invalid_argument for non-positive λ or K_D, or a K_D not of one entry per joint.
  void check(int joints) const {
    if (!std::isfinite(lambda) || !(lambda > 0.0)) throw std::invalid_argument("SlotineLi: lambda must be > 0");
    check_joint_gains(kd, joints, "SlotineLi", "kd");
  }
};

template <class Model>
class SlotineLiT final : public AdaptiveLawT<Model, SlotineLiParamsT<Model>> {
  using Base = AdaptiveLawT<Model, SlotineLiParamsT<Model>>;

 public:
  using Base::Base;
  using typename Base::Vec, typename Base::Theta;

  Vec compute(const ControlInputT<Model>& in) override;

  void trace_columns(ColumnSink& out) const override;  // θ̂ after the step's update, s

  const Vec& sliding_variable() const { return s_; }  // s of the last compute()

 private:
  using Base::estimate_, Base::params_, Base::regressor_;
  std::vector<std::string> s_names_ = joint_column_names("s_", regressor_.joints(), "_rad_s");
  Vec s_ = zero_joints<Vec>(regressor_.joints());
  Vec e1_ = s_, e2_ = s_, dq_r_ = s_, ddq_r_ = s_;  // compute()'s workspaces
  Theta gradient_ = Theta::Zero(regressor_.parameters());  // Yᵀ s, sized once
};

extern template class SlotineLiT<Arm>;
extern template class SlotineLiT<ArmDynamics>;

using SlotineLi = SlotineLiT<Arm>;
using SlotineLiParams = SlotineLiParamsT<Arm>;

}  // namespace fdcmac
