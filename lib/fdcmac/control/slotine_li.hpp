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

#include <array>
#include <string>
#include <vector>

#include "fdcmac/control/controller.hpp"
#include "fdcmac/control/parameter_estimate.hpp"
#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/arm_dynamics.hpp"

namespace fdcmac {

// The law's gains; Γ and the projection are the model type's (the two-link arm's p1 … p5 and
// box, a chain's one gain per parameter).
template <class Model>
struct SlotineLiParamsT;

template <>
struct SlotineLiParamsT<Arm> {
  double lambda = 5.0;                 // 1/s: Λ = λ I
  Vec2 kd = Vec2(20.0, 20.0);          // N·m·s/rad: diagonal of K_D
  std::array<double, 5> adaptation{};  // Γ diagonal (p1..p5; p4, p5 only with gravity)
  double param_floor = 0.2;            // projection box [f θ0, θ0/f]
  double control_period = 1e-3;        // s: Tc, the Euler step of θ̂

  ArmParameters gains(const ClosedFormRegressor& y) const { return two_link_gains(adaptation, y.parameters() == 5); }
  ParameterProjection projection(const ArmParameters& theta0) const { return ParameterProjection(theta0, param_floor); }
};

template <>
struct SlotineLiParamsT<ArmDynamics> {
  double lambda = 5.0;           // 1/s: Λ = λ I
  VecX kd;                       // N·m·s/rad: diagonal of K_D, one per joint
  VecX adaptation;               // Γ diagonal, one per regressor parameter (≥ 0; 0 freezes it)
  double control_period = 1e-3;  // s: Tc, the Euler step of θ̂

  const VecX& gains(const ChainRegressor& /*y*/) const { return adaptation; }
  NoProjection projection(const VecX& /*theta0*/) const { return {}; }
};

template <class Model>
class SlotineLiT final : public ControllerT<Model> {
 public:
  using Vec = ArmVec<Model>;
  using Regressor = typename ArmTraits<Model>::Regressor;
  using Theta = typename Regressor::Theta;
  using Params = SlotineLiParamsT<Model>;

  // θ̂(0) = θ of `model` (its regressor's parameters_of_arm()).
  SlotineLiT(const Model& model, const Params& params);
  // θ̂(0) = theta0, one entry per parameter of `regressor`. Both throw std::invalid_argument for
  // non-positive λ, K_D or Tc, a negative or non-finite Γ, wrong sizes, or a bad projection floor.
  SlotineLiT(Regressor regressor, Theta theta0, const Params& params);

  Vec compute(const ControlInputT<Model>& in) override;

  void trace_columns(ColumnSink& out) const override;  // θ̂ after the step's update, s
  void lap_columns(ColumnSink& out) const override;    // θ̂ at lap end, projections
  void start_lap() override { estimate_.start_lap(); }
  std::optional<std::string> fault() const override;

  const Theta& estimate() const { return estimate_.value(); }
  const Vec& sliding_variable() const { return s_; }  // s of the last compute()
  const Regressor& regressor() const { return regressor_; }

 private:
  Regressor regressor_;
  Params params_;
  ParameterEstimateT<Model> estimate_;
  std::vector<std::string> s_names_;  // s_1_rad_s …
  Vec s_;
  Vec e1_, e2_, dq_r_, ddq_r_;  // compute()'s workspaces
  Theta gradient_;  // Yᵀ s, sized once
  bool non_finite_torque_ = false;
};

extern template class SlotineLiT<Arm>;
extern template class SlotineLiT<ArmDynamics>;

using SlotineLi = SlotineLiT<Arm>;
using SlotineLiParams = SlotineLiParamsT<Arm>;

}  // namespace fdcmac
