#include "fdcmac/control/slotine_li_config.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/control/joint_gain_key.hpp"
#include "fdcmac/control/slotine_li.hpp"
#include "fdcmac/model/arm_regressor_chain.hpp"

namespace fdcmac {
namespace {

std::unique_ptr<Controller> make(const SlotineLiConfig& c, const ControllerSetting& s) {
  return std::make_unique<SlotineLi>(Arm(model_arm(c.model, s)),
                                     SlotineLiParams{c.lambda, c.kd, c.adaptation, c.param_floor, s.control_period});
}

// With arm.description: Y from the model's chain (ChainRegressor), θ̂(0) the model's own
// parameters, Γ per parameter from link_adaptation.
std::unique_ptr<ControllerN> make_n(const SlotineLiConfig& c, const ControllerSettingN& s) {
  ChainRegressor y(*model_dynamics(c.model, s));
  VecX gamma(y.parameters());
  for (Eigen::Index k = 0; k < gamma.size(); ++k) {
    const Eigen::Index within = k % ChainRegressor::kPerSegment;  // m | m·c (3) | I (6)
    gamma(k) = c.link_adaptation(within == 0 ? 0 : within <= 3 ? 1 : 2);
  }
  VecX theta0 = y.parameters_of_arm();
  return std::make_unique<SlotineLiN>(std::move(y), std::move(theta0),
                                      SlotineLiNParams{c.lambda, c.kd_joints, gamma, s.control_period});
}

// When it runs on an arm of other than two joints the two-link Γ and box do not exist: refuse them at their key.
void check(MapReader& r, const SlotineLiConfig& c, double /*control_period*/, bool active) {
  if (c.joints == 2 || !active) return;
  for (const char* key : {"adaptation", "param_floor"}) {
    if (r.has(key)) {
      r.fail(key, fmt::format("expected no `{}` on a {}-joint arm: it is the two-link law's (p1 … p5); the n-joint law's Γ is "
                              "`link_adaptation` and it has no projection box", key, c.joints));
    }
  }
}

}  // namespace

const ConfigSection<SlotineLiConfig>& slotine_li_section() {
  static const ConfigSection<SlotineLiConfig> section = [] {
    using C = SlotineLiConfig;
    ConfigSection<C> s;
    declare_model_key(s, &C::model, "Used for the initial estimate θ̂(0).");
    s.number("lambda", &C::lambda, NumberRange::positive(), {"Λ = lambda·I", "1/s"});
    declare_joint_gain(s, "kd", &C::kd, &C::kd_joints, NumberRange::positive(),
                       {"K_D, a number or a list of one per joint: `[k1, k2]` on the two-link arm", "N·m·s/rad"});
    declare_adaptation_keys(s, &C::adaptation, &C::param_floor, "θ_i per unit of Yᵀs, per s");
    s.custom("link_adaptation",
             {"Γ of the n-joint law (`arm.description`) for every segment's [mass, first moments m·c, inertias about its "
              "origin]: a number (all three) or a list of three; not used on the two-link closed form",
              "kg, kg·m, kg·m² per unit of Yᵀs, per s"},
             "≥ 0",
             [](MapReader& r, C& c) {
               const std::vector<double> v = r.numbers_or_one(
                   "link_adaptation", {c.link_adaptation(0), c.link_adaptation(1), c.link_adaptation(2)}, 3,
                   NumberRange::non_negative(), "mass, first moments and inertias");
               c.link_adaptation = Eigen::Vector3d(v[0], v[1], v[2]);
             },
             [](const C& c) {
               return fmt::format("[{}, {}, {}]", number_text(c.link_adaptation(0)), number_text(c.link_adaptation(1)),
                                  number_text(c.link_adaptation(2)));
             })
        .when([](const C& c) {
          return c.joints != 2 || c.link_adaptation != Eigen::Vector3d(kDefaultLinkAdaptation[0], kDefaultLinkAdaptation[1],
                                                                       kDefaultLinkAdaptation[2]);
        })
        .note("0 freezes those parameters");
    return s;
  }();
  return section;
}

ControllerEntry slotine_li_controller() {
  ControllerEntry e = controller_entry<SlotineLiConfig>(
      "slotine_li",
      "Slotine & Li (1987): s = e2 + λe1, q̇r = q̇d − λe1, q̈r = q̈d − λe2, τ = Y(q, q̇, q̇r, q̈r) θ̂ − K_D s, "
      "θ̂̇ = −Γ Yᵀ s (Euler at Tc); it ignores `feedforward`. lib/fdcmac/control/slotine_li.hpp; on n joints "
      "Y built numerically from the description (10 inertial parameters per segment).",
      &slotine_li_section, &check, &make);
  e.make_n = [](const ControllerConfig& c, const ControllerSettingN& s) {
    return make_n(static_cast<const SlotineLiConfig&>(c), s);
  };
  return e;
}

}  // namespace fdcmac
