// `controller.type: adaptive_ct` (Craig–Hsu–Sastry adaptive computed torque, a baseline beyond
// the thesis): its config, key declarations and factory, for the two-link arm (θ = p1 … p5,
// `adaptation`, `param_floor`) and an n-joint arm from a description (θ = 10 inertial parameters
// per segment, `link_adaptation`), as slotine_li.
#pragma once

#include <array>

#include <Eigen/Core>

#include "fdcmac/control/controller_registry.hpp"
#include "fdcmac/control/slotine_li_config.hpp"

namespace fdcmac {

struct AdaptiveCtConfig final : ControllerConfigBase<AdaptiveCtConfig> {
  double gain = 0.5;                                 // Kp = Kv = gain·I
  ModelChoice model = ModelChoice::real;             // θ̂(0)
  bool feedforward = true;                           // q̈d in u
  double psi = 0.25;                                 // E1 = e2 + psi·e1, 1/s, 0 < psi < gain
  std::array<double, 5> adaptation = kDefaultAdaptation;  // Γ diagonal (p1..p5)
  double param_floor = 0.2;                          // θ̂ ∈ [f θ0, θ0/f]
  // Γ of the n-joint law for each segment's mass, first moments m·c and inertias about its
  // origin, per unit of WᵀM̂⁻¹E1, per s (as slotine_li's).
  Eigen::Vector3d link_adaptation = Eigen::Vector3d(kDefaultLinkAdaptation[0], kDefaultLinkAdaptation[1], kDefaultLinkAdaptation[2]);
};

const ConfigSection<AdaptiveCtConfig>& adaptive_ct_section();
ControllerEntry adaptive_ct_controller();

}  // namespace fdcmac
