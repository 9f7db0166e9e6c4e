#include "fdcmac/control/adaptive_computed_torque.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/LU>

namespace fdcmac {
AdaptiveComputedTorque::AdaptiveComputedTorque(const Arm& model, const AdaptiveComputedTorqueParams& params)
    : params_(params),
      gravity_(model.has_gravity()),
      estimate_(two_link_estimate(model, params.adaptation, params.param_floor)) {
  if (!std::isfinite(params.gain) || !(params.gain > 0.0)) throw std::invalid_argument("AdaptiveComputedTorque: gain must be > 0");
  if (!(params.psi > 0.0 && params.psi < params.gain)) {
    throw std::invalid_argument("AdaptiveComputedTorque: psi must be in (0, gain) for the SPR condition");
  }
  if (!std::isfinite(params.control_period) || !(params.control_period > 0.0)) {
    throw std::invalid_argument("AdaptiveComputedTorque: control_period must be > 0");
  }
}

Vec2 AdaptiveComputedTorque::compute(const ControlInput& in) {
  const double k = params_.gain;
  const Vec2 e1 = in.q - in.ref.q;
  const Vec2 e2 = in.dq - in.ref.dq;
  const Vec2 ddq_ff = params_.feedforward ? in.ref.ddq : Vec2::Zero();
  const Vec2 u = ddq_ff - k * e2 - k * e1;
  const ArmParameters& theta = estimate_.value();
  const Mat2 M_hat = mass_matrix_of(theta, in.q);
  // M̂ u + F̂ q̇ + Ĝ, evaluated like Arm::inverse_dynamics so that θ̂ = θ gives the same torque.
  const Vec2 tau = M_hat * u + coriolis_matrix_of(theta, in.q, in.dq) * in.dq + gravity_vector_of(theta, in.q);

  E1_ = e2 + params_.psi * e1;
  estimate_.clear_projected();
  if (has_prev_) {
    ddq_est_ = (in.dq - dq_prev_) / params_.control_period;  // backward difference for Craig's measured q̈
    const ArmRegressor W = arm_regressor(in.q, in.dq, in.dq, ddq_est_, gravity_);
    // θ̂ ← Proj(θ̂ − Tc Γ Wᵀ M̂⁻¹ E1); M̂ is positive definite inside the projection set.
    const Vec2 minv_E1 = M_hat.inverse() * E1_;
    estimate_.descend(params_.control_period, W.transpose() * minv_E1);
  }
  non_finite_torque_ = non_finite_torque_ || !tau.allFinite();
  dq_prev_ = in.dq;
  has_prev_ = true;
  return tau;
}

void AdaptiveComputedTorque::trace_columns(ColumnSink& out) const {
  estimate_.trace_columns(out);
  out.put("E1_1_rad_s", "rad/s", "the filtered error E1 = e2 + ψ e1 that drives the update", E1_(0));
  out.put("E1_2_rad_s", "rad/s", "the filtered error E1 = e2 + ψ e1 that drives the update", E1_(1));
  out.put("ddq_est_1_rad_s2", "rad/s²", "the backward-difference estimate of q̈ (q̇_k − q̇_{k−1}) / Tc", ddq_est_(0));
  out.put("ddq_est_2_rad_s2", "rad/s²", "the backward-difference estimate of q̈ (q̇_k − q̇_{k−1}) / Tc", ddq_est_(1));
  estimate_.projected_column(out);
}

void AdaptiveComputedTorque::lap_columns(ColumnSink& out) const { estimate_.lap_columns(out); }

std::optional<std::string> AdaptiveComputedTorque::fault() const {
  if (estimate_.non_finite() || non_finite_torque_) return std::string("non-finite parameter estimate or torque");
  return std::nullopt;
}

}  // namespace fdcmac
