// `controller.type: slotine_li` (a baseline beyond the thesis): its config, key declarations
// and factory, for the two-link arm (SlotineLi, θ = p1 … p5) and an n-joint arm from a
// description (SlotineLiN, θ = 10 inertial parameters per segment): `adaptation` and
// `param_floor` are the two-link law's, `link_adaptation` the n-joint law's Γ.
#pragma once

#include <array>

#include "fdcmac/control/controller_registry.hpp"
#include "fdcmac/model/arm_dynamics.hpp"
#include "fdcmac/model/types.hpp"

namespace fdcmac {

// Γ of the adaptive baselines (slotine_li, adaptive_ct) for p1..p5; docs/config.md says why.
inline constexpr std::array<double, 5> kDefaultAdaptation{1000.0, 1000.0, 1000.0, 10.0, 10.0};

// Γ of slotine_li on an n-joint arm for [m, m·c, I] of every segment; docs/config.md says why.
inline constexpr std::array<double, 3> kDefaultLinkAdaptation{10.0, 10.0, 10.0};

struct SlotineLiConfig final : ControllerConfigBase<SlotineLiConfig> {
  ModelChoice model = ModelChoice::real;             // θ̂(0)
  double lambda = 5.0;                               // Λ = lambda·I, 1/s
  Vec2 kd = Vec2(20.0, 20.0);                        // K_D diagonal, N·m·s/rad
  std::array<double, 5> adaptation = kDefaultAdaptation;  // Γ diagonal (p1..p5)
  double param_floor = 0.2;                          // θ̂ ∈ [f θ0, θ0/f]
  VecX kd_joints;                                    // kd, one per joint of the arm read for
  // Γ of the n-joint law for each segment's mass, first moments m·c and inertias about its
  // origin (urdf_arm.hpp's parameter order), per unit of Yᵀs, per s.
  Eigen::Vector3d link_adaptation = Eigen::Vector3d(kDefaultLinkAdaptation[0], kDefaultLinkAdaptation[1], kDefaultLinkAdaptation[2]);
};

// The keys both adaptive baselines declare, Γ and the projection floor f; `gamma_unit` is Γ's
// unit in that controller's update law.
template <class C>
void declare_adaptation_keys(ConfigSection<C>& s, std::array<double, 5> C::*adaptation, double C::*param_floor,
                             const char* gamma_unit) {
  // The closed-form two-link law's Γ and box: an arm from a description refuses them (two_link.urdf
  // too), so its resolved config omits them.
  const auto two_link_only = [](const C& c) { return !c.described; };
  s.five("adaptation", adaptation, NumberRange::non_negative(), "Γ of all five parameters p1..p5",
         {"Γ = diag(γ1 … γ5) for p1 … p5, a number (all five) or a list of five; γ4, γ5 are used only with gravity. "
          "The closed-form two-link arm only: refused with `arm.description`",
          gamma_unit})
      .note("0 freezes that parameter")
      .when(two_link_only);
  s.number("param_floor", param_floor, NumberRange{0.0, 1.0, true, true},
           {"f of the projection box [f θ̂(0), θ̂(0)/f]. The closed-form two-link arm only: refused with `arm.description`"})
      .when(two_link_only);
}

const ConfigSection<SlotineLiConfig>& slotine_li_section();
ControllerEntry slotine_li_controller();

}  // namespace fdcmac
