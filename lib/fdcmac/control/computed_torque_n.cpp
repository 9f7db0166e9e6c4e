// ComputedTorqueN (lib/fdcmac/control/computed_torque_n.hpp).
#include "fdcmac/control/computed_torque_n.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace fdcmac {

void check_joint_gains(const VecX& gains, int joints, const char* who, const char* what) {
  if (gains.size() != joints) {
    throw std::invalid_argument(fmt::format("{}: {} has {} entries, the arm has {} joints", who, what, gains.size(), joints));
  }
  for (Eigen::Index i = 0; i < gains.size(); ++i) {
    if (!std::isfinite(gains(i)) || !(gains(i) > 0.0)) {
      throw std::invalid_argument(fmt::format("{}: {} of joint {} must be finite and > 0, got {}", who, what, i + 1, gains(i)));
    }
  }
}

ComputedTorqueN::ComputedTorqueN(std::unique_ptr<ArmDynamics> model, const ComputedTorqueNParams& params)
    : model_(std::move(model)), params_(params) {
  if (!model_) throw std::invalid_argument("ComputedTorqueN: no model");
  check_joint_gains(params.kp, model_->joints(), "ComputedTorqueN", "kp");
  check_joint_gains(params.kv, model_->joints(), "ComputedTorqueN", "kv");
}

VecX ComputedTorqueN::compute(const ControlInputN& in) {
  const VecX e1 = in.q - in.ref.q;
  const VecX e2 = in.dq - in.ref.dq;
  VecX a = -params_.kv.cwiseProduct(e2) - params_.kp.cwiseProduct(e1);  // eq. 2.2.0.10
  if (params_.feedforward) a += in.ref.ddq;
  return model_->mass_matrix(in.q) * a + model_->bias(in.q, in.dq);  // M̂ a + V̂ + Ĝ
}

}  // namespace fdcmac
