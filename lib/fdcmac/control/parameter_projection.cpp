#include "fdcmac/control/parameter_projection.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace fdcmac {

ParameterProjection::ParameterProjection(const ArmParameters& theta0, double floor) {
  if (!(floor > 0.0 && floor < 1.0)) {
    throw std::invalid_argument(fmt::format("ParameterProjection: floor must be in (0, 1), got {}", floor));
  }
  if (theta0.size() != 3 && theta0.size() != 5) {
    throw std::invalid_argument("ParameterProjection: θ0 must have 3 or 5 entries");
  }
  for (Eigen::Index i = 0; i < theta0.size(); ++i) {
    if (!std::isfinite(theta0(i)) || !(theta0(i) > 0.0)) {
      throw std::invalid_argument(fmt::format("ParameterProjection: θ0 entry p{} must be finite and > 0, got {}", i + 1, theta0(i)));
    }
  }
  if (theta0(2) * theta0(2) > (1.0 - kInertiaMargin) * theta0(0) * theta0(1)) {
    throw std::invalid_argument(fmt::format(
        "ParameterProjection: the initial estimate has p3² = {} > (1 − {}) p1 p2 = {} (m1 too small against m2)",
        theta0(2) * theta0(2), kInertiaMargin, (1.0 - kInertiaMargin) * theta0(0) * theta0(1)));
  }
  lo_ = floor * theta0;
  hi_ = theta0 / floor;
}

bool ParameterProjection::project(ArmParameters& theta) const {
  const ArmParameters before = theta;
  theta = theta.cwiseMax(lo_).cwiseMin(hi_);
  const double p3_max = std::sqrt((1.0 - kInertiaMargin) * theta(0) * theta(1));
  if (theta(2) > p3_max) theta(2) = p3_max;
  return theta != before;
}

bool ParameterProjection::contains(const ArmParameters& theta) const {
  if (theta.size() != lo_.size()) return false;
  for (Eigen::Index i = 0; i < theta.size(); ++i) {
    if (!(theta(i) >= lo_(i) && theta(i) <= hi_(i))) return false;
  }
  return theta(2) * theta(2) <= (1.0 - kInertiaMargin) * theta(0) * theta(1) * (1.0 + 1e-12);
}

}  // namespace fdcmac
