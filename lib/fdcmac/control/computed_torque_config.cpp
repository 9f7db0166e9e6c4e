#include "fdcmac/control/computed_torque_config.hpp"

#include "fdcmac/control/computed_torque.hpp"

namespace fdcmac {
namespace {

// On every arm: Kp = Kv = gain·I.
template <class Model>
std::unique_ptr<ControllerT<Model>> make(const ComputedTorqueConfig& c, const ControllerSettingT<Model>& s) {
  return std::make_unique<ComputedTorqueT<Model>>(controller_model(c.model, s), ComputedTorqueParams{c.gain, c.feedforward});
}

void declare(ConfigSection<ComputedTorqueConfig>& s) {
  s.number("gain", &ComputedTorqueConfig::gain, NumberRange::positive(), {"Kp = Kv = gain·I", "1/s², 1/s"});
  declare_model_key(s, &ComputedTorqueConfig::model, "Used for M̂, F̂.");
  s.boolean("feedforward", &ComputedTorqueConfig::feedforward,
            {"include q̈d in the law (SPEC §7; off is a candidate explanation of C4)"});
}

}  // namespace

ControllerEntry computed_torque_controller() {
  return controller_entry<ComputedTorqueConfig>(
      "τ = M̂(q)(q̈d − Kv e2 − Kp e1) + F̂(q, q̇) (SPEC §7), with the model `model` names.",
      &declare, nullptr, &make<Arm>, &make<ArmDynamics>);
}

}  // namespace fdcmac
