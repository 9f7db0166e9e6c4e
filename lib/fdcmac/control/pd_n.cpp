// PdN (lib/fdcmac/control/pd_n.hpp).
#include "fdcmac/control/pd_n.hpp"

#include <stdexcept>
#include <utility>

#include "fdcmac/control/computed_torque_n.hpp"

namespace fdcmac {

PdN::PdN(std::unique_ptr<ArmDynamics> model, const PdNParams& params) : model_(std::move(model)), params_(params) {
  if (!model_) throw std::invalid_argument("PdN: no model");
  check_joint_gains(params.kp, model_->joints(), "PdN", "kp");
  check_joint_gains(params.kv, model_->joints(), "PdN", "kv");
}

VecX PdN::compute(const ControlInputN& in) {
  VecX tau = -params_.kp.cwiseProduct(in.q - in.ref.q) - params_.kv.cwiseProduct(in.dq - in.ref.dq);
  if (params_.feedforward) tau += model_->mass_matrix(in.q) * in.ref.ddq;
  tau += model_->gravity(in.q);  // gravity compensation
  return tau;
}

}  // namespace fdcmac
