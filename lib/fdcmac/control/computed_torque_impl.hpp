// ComputedTorqueT's definitions (computed_torque.hpp), included only by the instantiation
// units computed_torque_two_link.cpp and computed_torque_serial.cpp.
#pragma once

#include <cmath>
#include <stdexcept>
#include <utility>

#include "fdcmac/control/computed_torque.hpp"
#include "fdcmac/control/joint_gains.hpp"
#include "fdcmac/model/arm_model.hpp"

namespace fdcmac {

template <class Model>
ComputedTorqueT<Model>::ComputedTorqueT(OwnedModel<Model> model, const ComputedTorqueParamsT<Model>& params)
    : model_(std::move(model)), params_(params) {
  check_joint_gains(params_.kp, model_->joints(), "ComputedTorque", "kp");
  check_joint_gains(params_.kv, model_->joints(), "ComputedTorque", "kv");
}

template <class Model>
ComputedTorqueT<Model>::ComputedTorqueT(OwnedModel<Model> model, const ComputedTorqueParams& params)
    : model_(std::move(model)) {
  if (!std::isfinite(params.gain) || params.gain <= 0.0) {
    throw std::invalid_argument("ComputedTorque: gain must be finite and > 0");
  }
  params_.kp = zero_joints<Vec>(model_->joints());
  params_.kp.setConstant(params.gain);
  params_.kv = params_.kp;
  params_.feedforward = params.feedforward;
}

template <class Model>
typename ComputedTorqueT<Model>::Vec ComputedTorqueT<Model>::compute(const ControlInputT<Model>& in) {
  if constexpr (ArmTraits<Model>::kJoints == Eigen::Dynamic) {
    // The same a, entry by entry in the same order ((q̈d − kv e2) − kp e1), into the member
    // workspace: on a chain nothing is allocated but the returned τ.
    const Eigen::Index n = in.q.size();
    a_.resize(n);
    for (Eigen::Index j = 0; j < n; ++j) {
      const double ff = params_.feedforward ? in.ref.ddq(j) : 0.0;
      a_(j) = (ff - params_.kv(j) * (in.dq(j) - in.ref.dq(j))) - params_.kp(j) * (in.q(j) - in.ref.q(j));
    }
    return model_->inverse_dynamics(in.q, in.dq, a_);  // M̂ a + V̂ + Ĝ
  }
  const Vec e1 = in.q - in.ref.q;
  const Vec e2 = in.dq - in.ref.dq;
  const Vec ddq_ff = params_.feedforward ? Vec(in.ref.ddq) : zero_joints<Vec>(static_cast<int>(in.q.size()));
  const Vec a = ddq_ff - params_.kv.cwiseProduct(e2) - params_.kp.cwiseProduct(e1);  // eq. 2.2.0.10
  return model_->inverse_dynamics(in.q, in.dq, a);                                    // M̂ a + V̂ + Ĝ
}

}  // namespace fdcmac
