// `controller.type: computed_torque` (SPEC §7): its config, key declarations and factory.
#pragma once

#include "fdcmac/control/controller_registry.hpp"

namespace fdcmac {

struct ComputedTorqueConfig final : ControllerConfigBase<ComputedTorqueConfig> {
  double gain = 0.5;                      // k: Kp = Kv = k·I
  ModelChoice model = ModelChoice::real;  // the masses of M̂, F̂
  bool feedforward = true;                // include q̈d
};

}  // namespace fdcmac
