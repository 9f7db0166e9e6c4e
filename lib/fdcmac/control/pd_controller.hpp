// PD baseline (controller.type: pd) on every arm model type (model/arm_model.hpp), e1 = q − qd,
// e2 = q̇ − q̇d:
//
//   τ = −Kp e1 − Kv e2  (+ M̂(q) q̈d with feedforward)  (+ Ĝ(q) when the model has gravity)
//
// Kp, Kv diagonal (N·m/rad, N·m·s/rad), one entry per joint. M̂, Ĝ are the controller's model
// (controller.model: real or nominal). The gravity term is PD with gravity compensation
// (Takegaki–Arimoto): with the exact Ĝ the regulator is globally asymptotically stable for any
// Kp, Kv > 0; without it a vertical arm settles with a steady offset Kp⁻¹ G. Nothing cancels the
// Coriolis torque V, so on a moving reference the error is of order Kp⁻¹ (V + M̃ q̈d).
#pragma once

#include "fdcmac/control/controller.hpp"
#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/arm_dynamics.hpp"

namespace fdcmac {

template <class Model>
struct PdParamsT {
  ArmVec<Model> kp = default_gain(100.0);  // N·m/rad, diagonal of Kp
  ArmVec<Model> kv = default_gain(20.0);   // N·m·s/rad, diagonal of Kv
  bool feedforward = true;                 // add M̂(q) q̈d

 private:
  // The two-link defaults; a dynamic-size arm has no default (its gains come from the config).
  static ArmVec<Model> default_gain(double k) {
    ArmVec<Model> v = zero_joints<ArmVec<Model>>(0);
    v.setConstant(k);
    return v;
  }
};

template <class Model>
class PdT final : public ControllerT<Model> {
 public:
  using Vec = ArmVec<Model>;
  // Throws std::invalid_argument unless kp and kv have one finite entry > 0 per joint.
  PdT(OwnedModel<Model> model, const PdParamsT<Model>& params);
  Vec compute(const ControlInputT<Model>& in) override;

 private:
  OwnedModel<Model> model_;
  PdParamsT<Model> params_;
};

extern template class PdT<Arm>;
extern template class PdT<ArmDynamics>;

using PdController = PdT<Arm>;
using PdParams = PdParamsT<Arm>;

}  // namespace fdcmac
