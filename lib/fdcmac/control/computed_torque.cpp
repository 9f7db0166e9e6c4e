#include "fdcmac/control/computed_torque.hpp"

#include <cmath>
#include <stdexcept>

namespace fdcmac {

ComputedTorque::ComputedTorque(const Arm& model, const ComputedTorqueParams& params)
    : model_(model), params_(params) {
  if (!std::isfinite(params.gain) || params.gain <= 0.0) {
    throw std::invalid_argument("ComputedTorque: gain must be finite and > 0");
  }
}

Vec2 ComputedTorque::compute(const ControlInput& in) {
  const Vec2 e1 = in.q - in.ref.q;
  const Vec2 e2 = in.dq - in.ref.dq;
  const Vec2 ddq_ff = params_.feedforward ? in.ref.ddq : Vec2::Zero();
  const Vec2 a = ddq_ff - params_.gain * e2 - params_.gain * e1;  // eq. 2.2.0.10, Kp = Kv = k·I
  return model_.inverse_dynamics(in.q, in.dq, a);                  // M̂ a + F̂ q̇
}

}  // namespace fdcmac
