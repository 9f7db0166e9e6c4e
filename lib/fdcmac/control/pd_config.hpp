// `controller.type: pd` (a baseline beyond the thesis): its config, key declarations and factory.
#pragma once

#include "fdcmac/control/controller_registry.hpp"
#include "fdcmac/model/types.hpp"

namespace fdcmac {

struct PdConfig final : ControllerConfigBase<PdConfig> {
  ModelChoice model = ModelChoice::real;  // the masses of M̂, Ĝ
  bool feedforward = true;                // add M̂(q) q̈d
  Vec2 kp = Vec2(100.0, 100.0);           // Kp diagonal, N·m/rad
  Vec2 kv = Vec2(20.0, 20.0);             // Kv diagonal, N·m·s/rad
};

const ConfigSection<PdConfig>& pd_section();
ControllerEntry pd_controller();

}  // namespace fdcmac
