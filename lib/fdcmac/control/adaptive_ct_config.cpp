#include "fdcmac/control/adaptive_ct_config.hpp"

#include <fmt/format.h>

#include "fdcmac/control/adaptive_computed_torque.hpp"

namespace fdcmac {
namespace {

template <class Model>
std::unique_ptr<ControllerT<Model>> make(const AdaptiveCtConfig& c, const ControllerSettingT<Model>& s) {
  return make_adaptive_law<AdaptiveComputedTorqueT>(c.model, c, s, AdaptiveComputedTorqueParamsT<Model>{{}, c.gain, c.psi, c.feedforward});
}

void check(MapReader& r, const AdaptiveCtConfig& c, double /*control_period*/, bool active) {
  refuse_other_arm_kind_adaptation_keys(r, c.described, active);
  // (s + ψ)/(s² + k s + k) is strictly positive real only for ψ < Kv = k.
  if (active && !(c.psi < c.gain)) {
    r.fail(r.has("psi") ? "psi" : "gain",
           fmt::format("expected psi < gain (Craig's SPR condition, Kv = gain), got psi = {} and gain = {}", c.psi, c.gain));
  }
}

void declare(ConfigSection<AdaptiveCtConfig>& s) {
  s.number("gain", &AdaptiveCtConfig::gain, NumberRange::positive(), {"Kp = Kv = gain·I", "1/s², 1/s"});
  declare_model_key(s, &AdaptiveCtConfig::model, "Used for the initial estimate θ̂(0).");
  s.boolean("feedforward", &AdaptiveCtConfig::feedforward, {"include q̈d in u"});
  s.number("psi", &AdaptiveCtConfig::psi, NumberRange::positive(), {"ψ of E1 = e2 + ψ e1", "1/s"})
      .note("< `gain` (strict positive realness of (s + ψ)/(s² + k s + k))");
  declare_adaptation_keys(s, "WᵀM̂⁻¹E1");
}

}  // namespace

ControllerEntry adaptive_ct_controller() {
  return controller_entry<AdaptiveCtConfig>(
      "Craig–Hsu–Sastry adaptive computed torque (thesis ch. 2.3): τ = M̂(q)(q̈d − Kv e2 − Kp e1) + F̂ q̇ + Ĝ from θ̂, "
      "Kp = Kv = `gain`, θ̂̇ = −Γ Wᵀ M̂⁻¹ E1 with E1 = e2 + ψ e1, W at the backward-difference q̈. "
      "lib/fdcmac/control/adaptive_computed_torque.hpp; on n joints W and M̂ from the regressor built numerically from "
      "the description (10 inertial parameters per segment), no projection.",
      &declare, &check, &make<Arm>, &make<ArmDynamics>);
}

}  // namespace fdcmac
