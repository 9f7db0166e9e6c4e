// `controller.type: pd` (a baseline beyond the thesis): its config, key declarations and factory,
// for the two-link arm (PdController) and an n-joint arm from a description (PdT<ArmDynamics>): one law, PdT.
#pragma once

#include "fdcmac/control/controller_registry.hpp"
#include "fdcmac/model/arm_dynamics.hpp"
#include "fdcmac/model/types.hpp"

namespace fdcmac {

struct PdConfig final : ControllerConfigBase<PdConfig> {
  ModelChoice model = ModelChoice::real;  // the masses of M̂, Ĝ
  bool feedforward = true;                // add M̂(q) q̈d
  Vec2 kp = Vec2(100.0, 100.0);           // Kp diagonal, N·m/rad (two-link)
  Vec2 kv = Vec2(20.0, 20.0);             // Kv diagonal, N·m·s/rad (two-link)
  VecX kp_joints, kv_joints;              // the same keys, one per joint of the arm read for
};

}  // namespace fdcmac
