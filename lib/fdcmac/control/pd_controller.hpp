// PD baseline (controller.type: pd), e1 = q − qd, e2 = q̇ − q̇d:
//
//   τ = −Kp e1 − Kv e2  (+ M̂(q) q̈d with feedforward)  (+ Ĝ(q) when the model has gravity)
//
// Kp, Kv diagonal (N·m/rad, N·m·s/rad). M̂, Ĝ are the controller's model (controller.model:
// real or nominal). The gravity term is PD with gravity compensation (Takegaki–Arimoto): with
// the exact Ĝ the regulator is globally asymptotically stable for any Kp, Kv > 0; without it a
// vertical arm settles with a steady offset Kp⁻¹ G. Nothing cancels the Coriolis torque
// F q̇, so on a moving reference the error is of order Kp⁻¹ (F q̇ + M̃ q̈d).
#pragma once

#include "fdcmac/model/arm.hpp"
#include "fdcmac/control/controller.hpp"

namespace fdcmac {

struct PdParams {
  Vec2 kp = Vec2(100.0, 100.0);  // N·m/rad, diagonal of Kp
  Vec2 kv = Vec2(20.0, 20.0);    // N·m·s/rad, diagonal of Kv
  bool feedforward = true;       // add M̂(q) q̈d
};

class PdController final : public Controller {
 public:
  // Throws std::invalid_argument unless every gain is finite and > 0.
  PdController(const Arm& model, const PdParams& params);
  Vec2 compute(const ControlInput& in) override;

 private:
  Arm model_;
  PdParams params_;
};

}  // namespace fdcmac
