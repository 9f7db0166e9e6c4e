// The check of a law's per-joint gains (computed torque's Kp, Kv; PD's; Slotine–Li's K_D), on
// every arm model type: one finite entry > 0 per joint.
#pragma once

#include <Eigen/Core>

#include "fdcmac/model/types.hpp"

namespace fdcmac {

// Throws std::invalid_argument "<who>: <what> has m entries, the arm has n joints" or
// "<who>: <what> of joint i must be finite and > 0, got x".
void check_joint_gains(const Eigen::Ref<const VecX>& gains, int joints, const char* who, const char* what);

}  // namespace fdcmac
