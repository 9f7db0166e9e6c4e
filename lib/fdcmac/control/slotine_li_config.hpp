// `controller.type: slotine_li` (a baseline beyond the thesis): its config, key declarations
// and factory, for the two-link arm (SlotineLi, θ = p1 … p5) and an n-joint arm from a
// description (SlotineLiT<ArmDynamics>, θ = 10 inertial parameters per segment); Γ and the
// projection are parameter_estimate_config.hpp's keys.
#pragma once

#include "fdcmac/control/controller_registry.hpp"
#include "fdcmac/control/parameter_estimate_config.hpp"
#include "fdcmac/model/arm_dynamics.hpp"
#include "fdcmac/model/types.hpp"

namespace fdcmac {

struct SlotineLiConfig final : ControllerConfigBase<SlotineLiConfig>, ParameterEstimateConfig {
  ModelChoice model = ModelChoice::real;  // θ̂(0)
  double lambda = 5.0;                    // Λ = lambda·I, 1/s
  Vec2 kd = Vec2(20.0, 20.0);             // K_D diagonal, N·m·s/rad
  VecX kd_joints;                         // kd, one per joint of the arm read for
};

}  // namespace fdcmac
