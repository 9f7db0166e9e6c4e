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
//
// Every arm model type (model/arm_model.hpp), with the model's regressor (ArmTraits::Regressor)
// and projection (ArmTraits::Projection), as Slotine–Li (slotine_li.hpp):
//   two-link closed form: θ = p1 … p3 (p4, p5 with gravity); M̂, F̂, Ĝ from arm_regressor.hpp's
//     closed forms of θ̂, M̂⁻¹ by the 2×2 inverse; the box of parameter_projection.hpp keeps M̂
//     positive definite.
//   chain from a robot description: θ = 10 inertial parameters per segment (arm_regressor_chain.hpp,
//     Y θ = M a + C v + G with the Christoffel C, so C(q, q̇) q̇ = V(q, q̇)): τ = Y(q, q̇, q̇, u) θ̂,
//     M̂ column by column from the same regressor, M̂ e_i = Y(q, 0, 0, e_i) θ̂ − Y(q, 0, 0, 0) θ̂,
//     and M̂⁻¹ E1 by Cholesky. The same q̈ difference (the law needs W(q, q̇, q̈); a filtered
//     form would change the two-link law's results). A chain has no projection (most of its
//     parameters have no sign), so nothing keeps M̂ positive definite: a step at which it is not
//     stops the run (fault()), as a non-finite estimate does.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "fdcmac/control/controller.hpp"
#include "fdcmac/control/parameter_estimate.hpp"
#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/arm_dynamics.hpp"
#include "fdcmac/model/arm_regressor.hpp"
#include "fdcmac/model/arm_regressor_chain.hpp"

namespace fdcmac {

// The law's gains over the model type's Γ, projection and Tc (ParameterAdaptationT; Tc is also
// the q̈ difference's step).
template <class Model>
struct AdaptiveComputedTorqueParamsT : ParameterAdaptationT<Model> {
  double gain = 0.5;        // k: Kp = k I (1/s²), Kv = k I (1/s)
  double psi = 0.25;        // 1/s, 0 < ψ < k
  bool feedforward = true;  // include q̈d in u

  // Throws std::invalid_argument for gain ≤ 0 and ψ outside (0, gain).
  void check(int /*joints*/) const {
    if (!std::isfinite(gain) || !(gain > 0.0)) throw std::invalid_argument("AdaptiveComputedTorque: gain must be > 0");
    if (!(psi > 0.0 && psi < gain)) throw std::invalid_argument("AdaptiveComputedTorque: psi must be in (0, gain) for the SPR condition");
  }
};

template <class Model>
class AdaptiveComputedTorqueT final : public AdaptiveLawT<Model, AdaptiveComputedTorqueParamsT<Model>> {
  using Base = AdaptiveLawT<Model, AdaptiveComputedTorqueParamsT<Model>>;

 public:
  using Base::Base;
  using typename Base::Vec;
  using Mat = ArmMat<Model>;

  Vec compute(const ControlInputT<Model>& in) override;

  void trace_columns(ColumnSink& out) const override;  // θ̂ after the step's update

 private:
  using Base::estimate_, Base::params_, Base::regressor_;
  std::vector<std::string> e1_names_ = joint_column_names("E1_", regressor_.joints(), "_rad_s");
  std::vector<std::string> ddq_names_ = joint_column_names("ddq_est_", regressor_.joints(), "_rad_s2");
  Vec dq_prev_ = zero_joints<Vec>(regressor_.joints());
  bool has_prev_ = false;
  Vec ddq_est_ = dq_prev_;
  Vec E1_ = dq_prev_;
  Mat M_hat_ = Mat::Zero(regressor_.joints(), regressor_.joints());  // M̂(q) of the last step
};

extern template class AdaptiveComputedTorqueT<Arm>;
extern template class AdaptiveComputedTorqueT<ArmDynamics>;

using AdaptiveComputedTorque = AdaptiveComputedTorqueT<Arm>;
using AdaptiveComputedTorqueParams = AdaptiveComputedTorqueParamsT<Arm>;

}  // namespace fdcmac
