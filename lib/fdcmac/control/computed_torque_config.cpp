#include "fdcmac/control/computed_torque_config.hpp"

#include "fdcmac/control/computed_torque.hpp"

namespace fdcmac {
namespace {

std::unique_ptr<Controller> make(const ComputedTorqueConfig& c, const ControllerSetting& s) {
  return std::make_unique<ComputedTorque>(Arm(model_arm(c.model, s)), ComputedTorqueParams{c.gain, c.feedforward});
}

// With arm.description: the same law, Kp = Kv = gain·I in n joints.
std::unique_ptr<ControllerN> make_n(const ComputedTorqueConfig& c, const ControllerSettingN& s) {
  return std::make_unique<ComputedTorqueN>(model_dynamics(c.model, s), ComputedTorqueParams{c.gain, c.feedforward});
}

}  // namespace

const ConfigSection<ComputedTorqueConfig>& computed_torque_section() {
  static const ConfigSection<ComputedTorqueConfig> section = [] {
    ConfigSection<ComputedTorqueConfig> s;
    s.number("gain", &ComputedTorqueConfig::gain, NumberRange::positive(), {"Kp = Kv = gain·I", "1/s², 1/s"});
    declare_model_key(s, &ComputedTorqueConfig::model, "Used for M̂, F̂.");
    s.boolean("feedforward", &ComputedTorqueConfig::feedforward,
              {"include q̈d in the law (SPEC §7; off is a candidate explanation of C4)"});
    return s;
  }();
  return section;
}

ControllerEntry computed_torque_controller() {
  ControllerEntry e = controller_entry<ComputedTorqueConfig>(
      "computed_torque", "τ = M̂(q)(q̈d − Kv e2 − Kp e1) + F̂(q, q̇) (SPEC §7), with the model `model` names.",
      &computed_torque_section, nullptr, &make);
  e.make_n = [](const ControllerConfig& c, const ControllerSettingN& s) {
    return make_n(static_cast<const ComputedTorqueConfig&>(c), s);
  };
  return e;
}

}  // namespace fdcmac
