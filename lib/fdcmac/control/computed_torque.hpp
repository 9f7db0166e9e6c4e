// Computed-torque baseline, eq. 2.2.0.10 (SPEC §7):
//   τ = M̂(q) (q̈d − Kv e2 − Kp e1) + F̂(q, q̇) q̇,   Kp = Kv = k·I,
// with e1 = q − qd, e2 = q̇ − q̇d. `model` is the controller's M̂, F̂: the plant's true masses
// ("real", ch. 6.1) or the nominal ones ("nominal", ch. 6.2); the experiment decides which.
// With feedforward off, q̈d is dropped from the law (a candidate explanation of claim C4).
#pragma once

#include "fdcmac/model/arm.hpp"
#include "fdcmac/control/controller.hpp"

namespace fdcmac {

struct ComputedTorqueParams {
  double gain = 0.5;        // k: Kp = k·I (1/s²), Kv = k·I (1/s)
  bool feedforward = true;  // include q̈d
};

class ComputedTorque final : public Controller {
 public:
  ComputedTorque(const Arm& model, const ComputedTorqueParams& params);
  Vec2 compute(const ControlInput& in) override;

 private:
  Arm model_;
  ComputedTorqueParams params_;
};

}  // namespace fdcmac
