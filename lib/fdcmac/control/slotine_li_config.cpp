#include "fdcmac/control/slotine_li_config.hpp"

#include <utility>

#include "fdcmac/control/joint_gain_key.hpp"
#include "fdcmac/control/slotine_li.hpp"

namespace fdcmac {
namespace {

template <class Model>
std::unique_ptr<ControllerT<Model>> make(const SlotineLiConfig& c, const ControllerSettingT<Model>& s) {
  SlotineLiParamsT<Model> params;
  params.lambda = c.lambda;
  params.kd = joint_gain<Model>(c.kd, c.kd_joints);
  return make_adaptive_law<SlotineLiT>(c.model, c, s, std::move(params));
}

void check(MapReader& r, const SlotineLiConfig& c, double /*control_period*/, bool active) {
  refuse_other_arm_kind_adaptation_keys(r, c.described, active);
}

void declare(ConfigSection<SlotineLiConfig>& s) {
  using C = SlotineLiConfig;
  declare_model_key(s, &C::model, "Used for the initial estimate θ̂(0).");
  s.number("lambda", &C::lambda, NumberRange::positive(), {"Λ = lambda·I", "1/s"});
  declare_joint_gain(s, "kd", &C::kd, &C::kd_joints, NumberRange::positive(),
                     {"K_D, a number or a list of one per joint: `[k1, k2]` on the two-link arm", "N·m·s/rad"});
  declare_adaptation_keys(s, "Yᵀs");
}

}  // namespace

ControllerEntry slotine_li_controller() {
  return controller_entry<SlotineLiConfig>(
      "Slotine & Li (1987): s = e2 + λe1, q̇r = q̇d − λe1, q̈r = q̈d − λe2, τ = Y(q, q̇, q̇r, q̈r) θ̂ − K_D s, "
      "θ̂̇ = −Γ Yᵀ s (Euler at Tc); it ignores `feedforward`. lib/fdcmac/control/slotine_li.hpp; on n joints "
      "Y built numerically from the description (10 inertial parameters per segment).",
      &declare, &check, &make<Arm>, &make<ArmDynamics>);
}

}  // namespace fdcmac
