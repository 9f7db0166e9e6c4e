#include "fdcmac/control/pd_config.hpp"

#include "fdcmac/control/joint_gain_key.hpp"
#include "fdcmac/control/pd_controller.hpp"

namespace fdcmac {
namespace {

std::unique_ptr<Controller> make(const PdConfig& c, const ControllerSetting& s) {
  return std::make_unique<PdController>(Arm(model_arm(c.model, s)), PdParams{c.kp, c.kv, c.feedforward});
}

// With arm.description: the same law, Kp, Kv one entry per joint.
std::unique_ptr<ControllerN> make_n(const PdConfig& c, const ControllerSettingN& s) {
  return std::make_unique<PdN>(model_dynamics(c.model, s), PdNParams{c.kp_joints, c.kv_joints, c.feedforward});
}

}  // namespace

const ConfigSection<PdConfig>& pd_section() {
  static const ConfigSection<PdConfig> section = [] {
    ConfigSection<PdConfig> s;
    declare_model_key(s, &PdConfig::model, "Used for M̂, Ĝ.");
    s.boolean("feedforward", &PdConfig::feedforward, {"add the term M̂(q) q̈d"});
    declare_joint_gain(s, "kp", &PdConfig::kp, &PdConfig::kp_joints, NumberRange::positive(),
                       {"Kp, a number (every joint) or a list of one per joint (diagonal): `[k1, k2]` on the two-link arm",
                        "N·m/rad"});
    declare_joint_gain(s, "kv", &PdConfig::kv, &PdConfig::kv_joints, NumberRange::positive(), {"Kv, likewise", "N·m·s/rad"});
    return s;
  }();
  return section;
}

ControllerEntry pd_controller() {
  ControllerEntry e = controller_entry<PdConfig>(
      "pd",
      "τ = −Kp e1 − Kv e2, plus M̂(q) q̈d when `feedforward` is on, plus the model's gravity "
      "compensation Ĝ(q) when the model has gravity. lib/fdcmac/control/pd_controller.hpp.",
      &pd_section, nullptr, &make);
  e.make_n = [](const ControllerConfig& c, const ControllerSettingN& s) { return make_n(static_cast<const PdConfig&>(c), s); };
  return e;
}

}  // namespace fdcmac
