// AdaptiveComputedTorqueT's definitions (adaptive_computed_torque.hpp), included only by the
// instantiation units adaptive_computed_torque_two_link.cpp and adaptive_computed_torque_serial.cpp.
#pragma once

#include <Eigen/LU>

#include "fdcmac/control/adaptive_computed_torque.hpp"

namespace fdcmac {

// The model's part of the law, by regressor type: τ = M̂(q) u + F̂(q, q̇) q̇ + Ĝ(q) of the estimate
// θ̂, with M̂(q) into `m_hat`; and M̂⁻¹ E1 into `out` (false when M̂ is not positive definite).
// The closed form's (inline, below) evaluate M̂, F̂, Ĝ as Arm::inverse_dynamics does, so θ̂ = θ
// gives the computed torque law's torque; a chain's (adaptive_computed_torque_serial.cpp) use
// its regressor.
inline Vec2 adaptive_ct_torque(const ClosedFormRegressor& /*y*/, const ArmParameters& theta, const Vec2& q, const Vec2& dq,
                               const Vec2& u, Mat2& m_hat) {
  m_hat = mass_matrix_of(theta, q);
  return m_hat * u + coriolis_matrix_of(theta, q, dq) * dq + gravity_vector_of(theta, q);
}
// M̂ is positive definite inside the projection set.
inline bool adaptive_ct_mass_solve(const Mat2& m_hat, const Vec2& e1, Vec2& out) {
  out = m_hat.inverse() * e1;
  return true;
}
VecX adaptive_ct_torque(const ChainRegressor& y, const VecX& theta, const VecX& q, const VecX& dq, const VecX& u, MatX& m_hat);
bool adaptive_ct_mass_solve(const MatX& m_hat, const VecX& e1, VecX& out);

template <class Model>
typename AdaptiveComputedTorqueT<Model>::Vec AdaptiveComputedTorqueT<Model>::compute(const ControlInputT<Model>& in) {
  const double k = params_.gain;
  const Vec e1 = in.q - in.ref.q;
  const Vec e2 = in.dq - in.ref.dq;
  const Vec ddq_ff = params_.feedforward ? Vec(in.ref.ddq) : zero_joints<Vec>(regressor_.joints());
  const Vec u = ddq_ff - k * e2 - k * e1;
  const Vec tau = adaptive_ct_torque(regressor_, estimate_.value(), in.q, in.dq, u, M_hat_);

  E1_ = e2 + params_.psi * e1;
  estimate_.clear_projected();
  bool indefinite_model = false;  // M̂ not positive definite (a chain only)
  if (has_prev_) {
    ddq_est_ = (in.dq - dq_prev_) / params_.control_period;  // backward difference for Craig's measured q̈
    const auto& W = regressor_(in.q, in.dq, in.dq, ddq_est_);
    // θ̂ ← Proj(θ̂ − Tc Γ Wᵀ M̂⁻¹ E1).
    Vec minv_E1;
    if (adaptive_ct_mass_solve(M_hat_, E1_, minv_E1)) {
      estimate_.descend(W.transpose() * minv_E1);
    } else {
      indefinite_model = true;
    }
  }
  dq_prev_ = in.dq;
  has_prev_ = true;
  if (estimate_.non_finite() || !tau.allFinite()) {
    this->set_fault("non-finite parameter estimate or torque");
  } else if (indefinite_model) {
    this->set_fault("the estimate's mass matrix M̂(q) is not positive definite (no projection on a chain)");
  }
  return tau;
}

template <class Model>
void AdaptiveComputedTorqueT<Model>::trace_columns(ColumnSink& out) const {
  estimate_.trace_columns(out);
  put_joints(out, e1_names_, E1_, "rad/s", "the filtered error E1 = e2 + ψ e1 that drives the update");
  put_joints(out, ddq_names_, ddq_est_, "rad/s²", "the backward-difference estimate of q̈ (q̇_k − q̇_{k−1}) / Tc");
  estimate_.projected_column(out);
}

}  // namespace fdcmac
