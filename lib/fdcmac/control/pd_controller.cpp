#include "fdcmac/control/pd_controller.hpp"

#include <cmath>
#include <stdexcept>

namespace fdcmac {

PdController::PdController(const Arm& model, const PdParams& params) : model_(model), params_(params) {
  for (int i = 0; i < 2; ++i) {
    if (!std::isfinite(params.kp(i)) || !(params.kp(i) > 0.0) || !std::isfinite(params.kv(i)) || !(params.kv(i) > 0.0)) {
      throw std::invalid_argument("PdController: kp and kv must be finite and > 0");
    }
  }
}

Vec2 PdController::compute(const ControlInput& in) {
  const Vec2 e1 = in.q - in.ref.q;
  const Vec2 e2 = in.dq - in.ref.dq;
  Vec2 tau = -params_.kp.cwiseProduct(e1) - params_.kv.cwiseProduct(e2);
  if (params_.feedforward) tau += model_.mass_matrix(in.q) * in.ref.ddq;
  if (model_.has_gravity()) tau += model_.gravity_vector(in.q);  // gravity compensation
  return tau;
}

}  // namespace fdcmac
