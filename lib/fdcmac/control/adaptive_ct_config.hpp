// `controller.type: adaptive_ct` (Craig–Hsu–Sastry adaptive computed torque, a baseline beyond
// the thesis): its config, key declarations and factory, for the two-link arm (θ = p1 … p5) and
// an n-joint arm from a description (θ = 10 inertial parameters per segment); Γ and the
// projection are parameter_estimate_config.hpp's keys, as slotine_li's.
#pragma once

#include "fdcmac/control/controller_registry.hpp"
#include "fdcmac/control/parameter_estimate_config.hpp"

namespace fdcmac {

struct AdaptiveCtConfig final : ControllerConfigBase<AdaptiveCtConfig>, ParameterEstimateConfig {
  double gain = 0.5;                      // Kp = Kv = gain·I
  ModelChoice model = ModelChoice::real;  // θ̂(0)
  bool feedforward = true;                // q̈d in u
  double psi = 0.25;                      // E1 = e2 + psi·e1, 1/s, 0 < psi < gain
};

}  // namespace fdcmac
