// `controller.type: slotine_li` (a baseline beyond the thesis): its config, key declarations
// and factory, for the two-link arm (SlotineLi, θ = p1 … p5) and an n-joint arm from a
// description (SlotineLiT<ArmDynamics>, θ = 10 inertial parameters per segment): `adaptation` and
// `param_floor` are the two-link law's, `link_adaptation` the n-joint law's Γ.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <fmt/format.h>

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

// `link_adaptation`, Γ of the n-joint law (both adaptive baselines) for every segment's [mass,
// first moments, inertias]; an arm from a description only (the resolved config of the closed
// form omits it). `gamma_unit` as for declare_adaptation_keys.
template <class C>
void declare_link_adaptation_key(ConfigSection<C>& s, Eigen::Vector3d C::*link_adaptation, const std::string& gamma_unit) {
  s.custom("link_adaptation",
           {"Γ of the n-joint law (`arm.description`) for every segment's [mass, first moments m·c, inertias about its "
            "origin]: a number (all three) or a list of three. An arm from `arm.description` only: refused on the closed-form "
            "two-link arm",
            "kg, kg·m, kg·m² per unit of " + gamma_unit},
           "≥ 0",
           [link_adaptation](MapReader& r, C& c) {
             const Eigen::Vector3d& g = c.*link_adaptation;
             const std::vector<double> v = r.numbers_or_one("link_adaptation", {g(0), g(1), g(2)}, 3, NumberRange::non_negative(),
                                                            "mass, first moments and inertias");
             c.*link_adaptation = Eigen::Vector3d(v[0], v[1], v[2]);
           },
           [link_adaptation](const C& c) {
             const Eigen::Vector3d& g = c.*link_adaptation;
             return fmt::format("[{}, {}, {}]", number_text(g(0)), number_text(g(1)), number_text(g(2)));
           })
      .when([](const C& c) { return c.described; })
      .note("0 freezes those parameters");
}

// When the controller runs, the keys of the other arm kind's law are refused at their key: the
// closed form's Γ (p1 … p5) and box on an arm from a description (two_link.urdf too), a chain's
// per-segment Γ (`link_adaptation`) on the closed form.
void refuse_other_arm_kind_adaptation_keys(MapReader& r, bool described, bool active);

const ConfigSection<SlotineLiConfig>& slotine_li_section();
ControllerEntry slotine_li_controller();

}  // namespace fdcmac
