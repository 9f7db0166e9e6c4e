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
  return SlotineLiParamsT<ArmDynamics>{c.lambda, c.kd_joints, chain_gains(y, c.link_adaptation), control_period};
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

void check(MapReader& r, const SlotineLiConfig& c, double /*control_period*/, bool active) {
  refuse_other_arm_kind_adaptation_keys(r, c.described, active);
}

}  // namespace

void refuse_other_arm_kind_adaptation_keys(MapReader& r, bool described, bool active) {
  if (!active) return;
  if (described) {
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

const ConfigSection<SlotineLiConfig>& slotine_li_section() {
  static const ConfigSection<SlotineLiConfig> section = [] {
    using C = SlotineLiConfig;
    ConfigSection<C> s;
    declare_model_key(s, &C::model, "Used for the initial estimate θ̂(0).");
    s.number("lambda", &C::lambda, NumberRange::positive(), {"Λ = lambda·I", "1/s"});
    declare_joint_gain(s, "kd", &C::kd, &C::kd_joints, NumberRange::positive(),
                       {"K_D, a number or a list of one per joint: `[k1, k2]` on the two-link arm", "N·m·s/rad"});
    declare_adaptation_keys(s, &C::adaptation, &C::param_floor, "θ_i per unit of Yᵀs, per s");
    declare_link_adaptation_key(s, &C::link_adaptation, "Yᵀs, per s");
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
