// ParameterEstimateT on any serial chain behind ArmDynamics (parameter_estimate.hpp), and the
// chain baselines' Γ.
#include "fdcmac/control/parameter_estimate_impl.hpp"

namespace fdcmac {
template class ParameterEstimateT<ArmDynamics>;

VecX chain_gains(const ChainRegressor& y, const Eigen::Vector3d& link_adaptation) {
  VecX gamma(y.parameters());
  for (Eigen::Index k = 0; k < gamma.size(); ++k) {
    const Eigen::Index within = k % ChainRegressor::kPerSegment;  // m | m·c (3) | I (6)
    gamma(k) = link_adaptation(within == 0 ? 0 : within <= 3 ? 1 : 2);
  }
  return gamma;
}
}  // namespace fdcmac
