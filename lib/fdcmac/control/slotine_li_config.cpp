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
  VecX gamma = chain_gains(y, c.link_adaptation);
  VecX theta0 = y.parameters_of_arm();
  return std::make_unique<SlotineLiN>(std::move(y), std::move(theta0),
                                      SlotineLiNParams{c.lambda, c.kd_joints, gamma, s.control_period});
}

void check(MapReader& r, const SlotineLiConfig& c, double /*control_period*/, bool active) {
  refuse_two_link_adaptation_keys(r, c.joints, active);
}

}  // namespace

void refuse_two_link_adaptation_keys(MapReader& r, int joints, bool active) {
  if (joints == 2 || !active) return;
  for (const char* key : {"adaptation", "param_floor"}) {
    if (r.has(key)) {
      r.fail(key, fmt::format("expected no `{}` on a {}-joint arm: it is the two-link law's (p1 … p5); the n-joint law's Γ is "
                              "`link_adaptation` and it has no projection box", key, joints));
    }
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
