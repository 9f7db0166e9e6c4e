#include "fdcmac/control/slotine_li_config.hpp"

#include "fdcmac/control/slotine_li.hpp"

namespace fdcmac {
namespace {

std::unique_ptr<Controller> make(const SlotineLiConfig& c, const ControllerSetting& s) {
  return std::make_unique<SlotineLi>(Arm(model_arm(c.model, s)),
                                     SlotineLiParams{c.lambda, c.kd, c.adaptation, c.param_floor, s.control_period});
}

}  // namespace

const ConfigSection<SlotineLiConfig>& slotine_li_section() {
  static const ConfigSection<SlotineLiConfig> section = [] {
    ConfigSection<SlotineLiConfig> s;
    declare_model_key(s, &SlotineLiConfig::model, "Used for the initial estimate θ̂(0).");
    s.number("lambda", &SlotineLiConfig::lambda, NumberRange::positive(), {"Λ = lambda·I", "1/s"});
    s.pair("kd", &SlotineLiConfig::kd, NumberRange::positive(), {"K_D, a number or `[k1, k2]`", "N·m·s/rad"}, true);
    declare_adaptation_keys(s, &SlotineLiConfig::adaptation, &SlotineLiConfig::param_floor, "θ_i per unit of Yᵀs, per s");
    return s;
  }();
  return section;
}

ControllerEntry slotine_li_controller() {
  return controller_entry<SlotineLiConfig>(
      "slotine_li",
      "Slotine & Li (1987): s = e2 + λe1, q̇r = q̇d − λe1, q̈r = q̈d − λe2, τ = Y(q, q̇, q̇r, q̈r) θ̂ − K_D s, "
      "θ̂̇ = −Γ Yᵀ s (Euler at Tc); it ignores `feedforward`. lib/fdcmac/control/slotine_li.hpp.",
      &slotine_li_section, nullptr, &make);
}

}  // namespace fdcmac
