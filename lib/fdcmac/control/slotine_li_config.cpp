#include "fdcmac/control/slotine_li_config.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/control/joint_gain_key.hpp"
#include "fdcmac/control/slotine_li.hpp"
#include "fdcmac/model/arm_regressor.hpp"
#include "fdcmac/model/arm_regressor_chain.hpp"

namespace fdcmac {
namespace {

// The law's gains on each arm: the two-link arm's Γ (p1 … p5) and box; a chain's Γ per
// parameter of its regressor from link_adaptation.
SlotineLiParamsT<Arm> slotine_li_params(const SlotineLiConfig& c, const ClosedFormRegressor& /*y*/, double control_period) {
  return SlotineLiParams{c.lambda, c.kd, c.adaptation, c.param_floor, control_period};
}

SlotineLiParamsT<ArmDynamics> slotine_li_params(const SlotineLiConfig& c, const ChainRegressor& y, double control_period) {
  VecX gamma(y.parameters());
  for (Eigen::Index k = 0; k < gamma.size(); ++k) {
    const Eigen::Index within = k % ChainRegressor::kPerSegment;  // m | m·c (3) | I (6)
    gamma(k) = c.link_adaptation(within == 0 ? 0 : within <= 3 ? 1 : 2);
  }
  return SlotineLiNParams{c.lambda, c.kd_joints, gamma, control_period};
}

// Y from the model (a chain's built numerically from its description), θ̂(0) the model's own parameters.
template <class Model>
std::unique_ptr<ControllerT<Model>> make(const SlotineLiConfig& c, const ControllerSettingT<Model>& s) {
  const OwnedModel<Model> model = controller_model(c.model, s);
  typename SlotineLiT<Model>::Regressor y(*model);
  auto theta0 = y.parameters_of_arm();
  const SlotineLiParamsT<Model> params = slotine_li_params(c, y, s.control_period);
  return std::make_unique<SlotineLiT<Model>>(std::move(y), std::move(theta0), params);
}

// When it runs, the keys of the other arm kind's law are refused at their key: the closed form's
// Γ (p1 … p5) and box on an arm from a description, a chain's per-segment Γ on the closed form.
void check(MapReader& r, const SlotineLiConfig& c, double /*control_period*/, bool active) {
  if (!active) return;
  if (c.described) {
    for (const char* key : {"adaptation", "param_floor"}) {
      if (r.has(key)) {
        r.fail(key, fmt::format("expected no `{}` with arm.description: it is the closed-form two-link law's (p1 … p5); on an "
                                "arm from a description Γ is `link_adaptation` and there is no projection box", key));
      }
    }
  } else if (r.has("link_adaptation")) {
    r.fail("link_adaptation", "expected no `link_adaptation` on the closed-form two-link arm: it is the Γ of the law on an arm "
                              "from arm.description (per segment); the two-link law's Γ is `adaptation`");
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
              "origin]: a number (all three) or a list of three. An arm from `arm.description` only: refused on the closed-form "
              "two-link arm",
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
        .when([](const C& c) { return c.described; })
        .note("0 freezes those parameters");
    return s;
  }();
  return section;
}

ControllerEntry slotine_li_controller() {
  return controller_entry<SlotineLiConfig>(
      "slotine_li",
      "Slotine & Li (1987): s = e2 + λe1, q̇r = q̇d − λe1, q̈r = q̈d − λe2, τ = Y(q, q̇, q̇r, q̈r) θ̂ − K_D s, "
      "θ̂̇ = −Γ Yᵀ s (Euler at Tc); it ignores `feedforward`. lib/fdcmac/control/slotine_li.hpp; on n joints "
      "Y built numerically from the description (10 inertial parameters per segment).",
      &slotine_li_section, &check, &make<Arm>, &make<ArmDynamics>);
}

}  // namespace fdcmac
