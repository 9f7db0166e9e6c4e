#include "fdcmac/control/joint_gains.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace fdcmac {

void check_joint_gains(const Eigen::Ref<const VecX>& gains, int joints, const char* who, const char* what) {
  if (gains.size() != joints) {
    throw std::invalid_argument(fmt::format("{}: {} has {} entries, the arm has {} joints", who, what, gains.size(), joints));
  }
  for (Eigen::Index i = 0; i < gains.size(); ++i) {
    if (!std::isfinite(gains(i)) || !(gains(i) > 0.0)) {
      throw std::invalid_argument(fmt::format("{}: {} of joint {} must be finite and > 0, got {}", who, what, i + 1, gains(i)));
    }
  }
}

}  // namespace fdcmac
