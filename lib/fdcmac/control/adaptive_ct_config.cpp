#include "fdcmac/control/adaptive_ct_config.hpp"

#include <fmt/format.h>

#include "fdcmac/control/adaptive_computed_torque.hpp"

namespace fdcmac {
namespace {

std::unique_ptr<Controller> make(const AdaptiveCtConfig& c, const ControllerSetting& s) {
  return std::make_unique<AdaptiveComputedTorque>(
      controller_model(c.model, s),
      AdaptiveComputedTorqueParams{c.gain, c.psi, c.feedforward, c.adaptation, c.param_floor, s.control_period});
}

void check(MapReader& r, const AdaptiveCtConfig& c, double /*control_period*/, bool active) {
  // (s + ψ)/(s² + k s + k) is strictly positive real only for ψ < Kv = k.
  if (active && !(c.psi < c.gain)) {
    r.fail(r.has("psi") ? "psi" : "gain",
           fmt::format("expected psi < gain (Craig's SPR condition, Kv = gain), got psi = {} and gain = {}", c.psi, c.gain));
  }
}

}  // namespace

const ConfigSection<AdaptiveCtConfig>& adaptive_ct_section() {
  static const ConfigSection<AdaptiveCtConfig> section = [] {
    ConfigSection<AdaptiveCtConfig> s;
    s.number("gain", &AdaptiveCtConfig::gain, NumberRange::positive(), {"Kp = Kv = gain·I", "1/s², 1/s"});
    declare_model_key(s, &AdaptiveCtConfig::model, "Used for the initial estimate θ̂(0).");
    s.boolean("feedforward", &AdaptiveCtConfig::feedforward, {"include q̈d in u"});
    s.number("psi", &AdaptiveCtConfig::psi, NumberRange::positive(), {"ψ of E1 = e2 + ψ e1", "1/s"})
        .note("< `gain` (strict positive realness of (s + ψ)/(s² + k s + k))");
    declare_adaptation_keys(s, &AdaptiveCtConfig::adaptation, &AdaptiveCtConfig::param_floor, "θ_i per unit of WᵀM̂⁻¹E1, per s");
    return s;
  }();
  return section;
}

ControllerEntry adaptive_ct_controller() {
  return controller_entry<AdaptiveCtConfig>(
      "adaptive_ct",
      "Craig–Hsu–Sastry adaptive computed torque (thesis ch. 2.3): τ = M̂(q)(q̈d − Kv e2 − Kp e1) + F̂ q̇ + Ĝ from θ̂, "
      "Kp = Kv = `gain`, θ̂̇ = −Γ Wᵀ M̂⁻¹ E1 with E1 = e2 + ψ e1. lib/fdcmac/control/adaptive_computed_torque.hpp.",
      &adaptive_ct_section, &check, &make);
}

}  // namespace fdcmac
