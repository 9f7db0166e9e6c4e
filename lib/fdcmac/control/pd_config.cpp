#include "fdcmac/control/pd_config.hpp"

#include "fdcmac/control/joint_gain_key.hpp"
#include "fdcmac/control/pd_controller.hpp"

namespace fdcmac {
namespace {

// On every arm: Kp, Kv one entry per joint.
template <class Model>
std::unique_ptr<ControllerT<Model>> make(const PdConfig& c, const ControllerSettingT<Model>& s) {
  return std::make_unique<PdT<Model>>(controller_model(c.model, s),
                                      PdParamsT<Model>{joint_gain<Model>(c.kp, c.kp_joints), joint_gain<Model>(c.kv, c.kv_joints),
                                                       c.feedforward});
}

void declare(ConfigSection<PdConfig>& s) {
  declare_model_key(s, &PdConfig::model, "Used for M̂, Ĝ.");
  s.boolean("feedforward", &PdConfig::feedforward, {"add the term M̂(q) q̈d"});
  declare_joint_gain(s, "kp", &PdConfig::kp, &PdConfig::kp_joints, NumberRange::positive(),
                     {"Kp, a number (every joint) or a list of one per joint (diagonal): `[k1, k2]` on the two-link arm",
                      "N·m/rad"});
  declare_joint_gain(s, "kv", &PdConfig::kv, &PdConfig::kv_joints, NumberRange::positive(), {"Kv, likewise", "N·m·s/rad"});
}

}  // namespace

ControllerEntry pd_controller() {
  return controller_entry<PdConfig>(
      "τ = −Kp e1 − Kv e2, plus M̂(q) q̈d when `feedforward` is on, plus the model's gravity "
      "compensation Ĝ(q) when the model has gravity. lib/fdcmac/control/pd_controller.hpp.",
      &declare, nullptr, &make<Arm>, &make<ArmDynamics>);
}

}  // namespace fdcmac
