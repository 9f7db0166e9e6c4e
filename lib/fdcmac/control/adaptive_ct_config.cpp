#include "fdcmac/control/adaptive_ct_config.hpp"

#include <memory>
#include <utility>

#include <fmt/format.h>

#include "fdcmac/control/adaptive_computed_torque.hpp"
#include "fdcmac/control/parameter_estimate.hpp"
#include "fdcmac/model/arm_regressor_chain.hpp"

namespace fdcmac {
namespace {

// The law on each arm: the closed form's θ̂(0) from its model's masses; on a chain W from the
// model's chain (ChainRegressor), θ̂(0) the model's own parameters, Γ per parameter from
// link_adaptation.
std::unique_ptr<ControllerT<Arm>> make(const AdaptiveCtConfig& c, const ControllerSettingT<Arm>& s) {
  return std::make_unique<AdaptiveComputedTorque>(
      controller_model(c.model, s),
      AdaptiveComputedTorqueParams{c.gain, c.psi, c.feedforward, c.adaptation, c.param_floor, s.control_period});
}

std::unique_ptr<ControllerT<ArmDynamics>> make(const AdaptiveCtConfig& c, const ControllerSettingT<ArmDynamics>& s) {
  ChainRegressor y(*controller_model(c.model, s));
  VecX gamma = chain_gains(y, c.link_adaptation);
  VecX theta0 = y.parameters_of_arm();
  return std::make_unique<AdaptiveComputedTorqueT<ArmDynamics>>(
      std::move(y), std::move(theta0),
      AdaptiveComputedTorqueParamsT<ArmDynamics>{c.gain, c.psi, c.feedforward, std::move(gamma), s.control_period});
}

void check(MapReader& r, const AdaptiveCtConfig& c, double /*control_period*/, bool active) {
  refuse_other_arm_kind_adaptation_keys(r, c.described, active);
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
    declare_link_adaptation_key(s, &AdaptiveCtConfig::link_adaptation, "WᵀM̂⁻¹E1, per s");
    return s;
  }();
  return section;
}

ControllerEntry adaptive_ct_controller() {
  return controller_entry<AdaptiveCtConfig>(
      "adaptive_ct",
      "Craig–Hsu–Sastry adaptive computed torque (thesis ch. 2.3): τ = M̂(q)(q̈d − Kv e2 − Kp e1) + F̂ q̇ + Ĝ from θ̂, "
      "Kp = Kv = `gain`, θ̂̇ = −Γ Wᵀ M̂⁻¹ E1 with E1 = e2 + ψ e1, W at the backward-difference q̈. "
      "lib/fdcmac/control/adaptive_computed_torque.hpp; on n joints W and M̂ from the regressor built numerically from "
      "the description (10 inertial parameters per segment), no projection.",
      &adaptive_ct_section, &check, &make, &make);
}

}  // namespace fdcmac
