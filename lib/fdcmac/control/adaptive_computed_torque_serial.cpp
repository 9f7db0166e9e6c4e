// AdaptiveComputedTorqueT on any serial chain behind ArmDynamics (adaptive_computed_torque.hpp),
// and the chain's part of the law: τ and M̂ from the regressor of the estimate.
#include "fdcmac/control/adaptive_computed_torque_impl.hpp"

#include <Eigen/Cholesky>

namespace fdcmac {

// Y θ̂ = M̂ a + Ĉ v + Ĝ: with v = q̇ the velocity terms are V̂(q, q̇), so τ = Y(q, q̇, q̇, u) θ̂;
// at q̇ = v = 0 only M̂ a + Ĝ is left, so M̂ e_i = Y(q, 0, 0, e_i) θ̂ − Y(q, 0, 0, 0) θ̂.
VecX adaptive_ct_torque(const ChainRegressor& y, const VecX& theta, const VecX& q, const VecX& dq, const VecX& u, MatX& m_hat) {
  const VecX tau = y(q, dq, dq, u) * theta;
  const Eigen::Index n = q.size();
  const VecX zero = VecX::Zero(n);
  const VecX g = y(q, zero, zero, zero) * theta;
  VecX unit = zero;
  for (Eigen::Index i = 0; i < n; ++i) {
    unit(i) = 1.0;
    m_hat.col(i).noalias() = y(q, zero, zero, unit) * theta;
    m_hat.col(i) -= g;
    unit(i) = 0.0;
  }
  return tau;
}

bool adaptive_ct_mass_solve(const MatX& m_hat, const VecX& e1, VecX& out) {
  const Eigen::LLT<MatX> llt(m_hat);
  if (llt.info() != Eigen::Success) return false;
  out = llt.solve(e1);
  return true;
}

template class AdaptiveComputedTorqueT<ArmDynamics>;

}  // namespace fdcmac
