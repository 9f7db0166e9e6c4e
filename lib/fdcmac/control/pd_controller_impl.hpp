// PdT's definitions (pd_controller.hpp), included only by the instantiation units
// pd_controller_two_link.cpp and pd_controller_serial.cpp.
#pragma once

#include <utility>

#include "fdcmac/control/joint_gains.hpp"
#include "fdcmac/control/pd_controller.hpp"

namespace fdcmac {

template <class Model>
PdT<Model>::PdT(OwnedModel<Model> model, const PdParamsT<Model>& params) : model_(std::move(model)), params_(params) {
  check_joint_gains(params_.kp, model_->joints(), "PdController", "kp");
  check_joint_gains(params_.kv, model_->joints(), "PdController", "kv");
}

template <class Model>
typename PdT<Model>::Vec PdT<Model>::compute(const ControlInputT<Model>& in) {
  const Vec e1 = in.q - in.ref.q;
  const Vec e2 = in.dq - in.ref.dq;
  Vec tau = -params_.kp.cwiseProduct(e1) - params_.kv.cwiseProduct(e2);
  if (params_.feedforward) tau += model_->mass_matrix(in.q) * in.ref.ddq;
  if (model_->has_gravity()) tau += model_->gravity(in.q);  // gravity compensation
  return tau;
}

}  // namespace fdcmac
