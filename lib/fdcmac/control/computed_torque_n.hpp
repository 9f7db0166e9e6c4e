// Computed torque in n joints (issue 15), eq. 2.2.0.10 (SPEC §7) with per-joint gains:
//   τ = M̂(q) (q̈d − Kv e2 − Kp e1) + V̂(q, q̇) + Ĝ(q),   Kp = diag(kp), Kv = diag(kv)
// e1 = q − qd, e2 = q̇ − q̇d. `model` is the controller's own ArmDynamics: the real plant's
// (payload included) or the nominal one; the experiment decides which. With feedforward off q̈d
// is dropped. With the exact model and kp = kv = k the closed loop is ë1 + k ė1 + k e1 = 0, as
// for the two-link law.
#pragma once

#include <memory>

#include "fdcmac/control/controller.hpp"
#include "fdcmac/model/arm_dynamics.hpp"

namespace fdcmac {

struct ComputedTorqueNParams {
  VecX kp;  // 1/s², one per joint
  VecX kv;  // 1/s
  bool feedforward = true;
};

class ComputedTorqueN final : public ControllerN {
 public:
  // Throws std::invalid_argument unless kp and kv have one finite, positive entry per joint.
  ComputedTorqueN(std::unique_ptr<ArmDynamics> model, const ComputedTorqueNParams& params);
  VecX compute(const ControlInputN& in) override;

 private:
  std::unique_ptr<ArmDynamics> model_;
  ComputedTorqueNParams params_;
};

// The gains' check shared by the n-joint laws: `gains` has `joints` finite entries > 0.
void check_joint_gains(const VecX& gains, int joints, const char* who, const char* what);

}  // namespace fdcmac
