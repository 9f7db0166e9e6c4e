// Computed-torque baseline, eq. 2.2.0.10 (SPEC §7), on every arm model type (model/arm_model.hpp):
//   τ = M̂(q) (q̈d − Kv e2 − Kp e1) + V̂(q, q̇) + Ĝ(q),   Kp = diag(kp), Kv = diag(kv),
// with e1 = q − qd, e2 = q̇ − q̇d; the thesis's law has Kp = Kv = k·I (ComputedTorqueParams).
// `model` is the controller's M̂, V̂ + Ĝ (model.inverse_dynamics: the closed form's M a + F q̇
// with its sincos memo on the two-link arm): the plant's true masses ("real", ch. 6.1, payload
// included) or the nominal ones ("nominal", ch. 6.2); the experiment decides which. With
// feedforward off, q̈d is dropped from the law (a candidate explanation of claim C4). With the
// exact model and kp = kv = k the closed loop is ë1 + k ė1 + k e1 = 0 on any arm.
#pragma once

#include "fdcmac/control/controller.hpp"
#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/arm_dynamics.hpp"

namespace fdcmac {

// The thesis's gains: Kp = k·I (1/s²), Kv = k·I (1/s).
struct ComputedTorqueParams {
  double gain = 0.5;        // k
  bool feedforward = true;  // include q̈d
};

// Per-joint gains, one entry per joint of the model.
template <class Model>
struct ComputedTorqueParamsT {
  ArmVec<Model> kp;  // 1/s²
  ArmVec<Model> kv;  // 1/s
  bool feedforward = true;
};

template <class Model>
class ComputedTorqueT final : public ControllerT<Model> {
 public:
  using Vec = ArmVec<Model>;
  // Throw std::invalid_argument unless every gain is finite and > 0, one per joint.
  ComputedTorqueT(OwnedModel<Model> model, const ComputedTorqueParamsT<Model>& params);
  ComputedTorqueT(OwnedModel<Model> model, const ComputedTorqueParams& params);
  Vec compute(const ControlInputT<Model>& in) override;

 private:
  OwnedModel<Model> model_;
  ComputedTorqueParamsT<Model> params_;
  Vec a_;  // the commanded acceleration's workspace (a chain's compute)
};

extern template class ComputedTorqueT<Arm>;
extern template class ComputedTorqueT<ArmDynamics>;

using ComputedTorque = ComputedTorqueT<Arm>;

}  // namespace fdcmac
