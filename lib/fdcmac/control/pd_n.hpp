// PD in n joints (issue 15), the two-link PD law (control/pd_controller.hpp) per joint:
//   τ = −Kp e1 − Kv e2  (+ M̂(q) q̈d with feedforward)  + Ĝ(q)
// e1 = q − qd, e2 = q̇ − q̇d, Kp, Kv diagonal (N·m/rad, N·m·s/rad). Ĝ is the model's gravity
// (zero without gravity): PD with gravity compensation (Takegaki–Arimoto).
#pragma once

#include <memory>

#include "fdcmac/control/controller.hpp"
#include "fdcmac/model/arm_dynamics.hpp"

namespace fdcmac {

struct PdNParams {
  VecX kp;  // N·m/rad, one per joint
  VecX kv;  // N·m·s/rad
  bool feedforward = true;
};

class PdN final : public ControllerN {
 public:
  // Throws std::invalid_argument unless kp and kv have one finite, positive entry per joint.
  PdN(std::unique_ptr<ArmDynamics> model, const PdNParams& params);
  VecX compute(const ControlInputN& in) override;

 private:
  std::unique_ptr<ArmDynamics> model_;
  PdNParams params_;
};

}  // namespace fdcmac
