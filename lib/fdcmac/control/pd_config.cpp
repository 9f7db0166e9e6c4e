#include "fdcmac/control/pd_config.hpp"

#include "fdcmac/control/pd_controller.hpp"

namespace fdcmac {
namespace {

std::unique_ptr<Controller> make(const PdConfig& c, const ControllerSetting& s) {
  return std::make_unique<PdController>(Arm(model_arm(c.model, s)), PdParams{c.kp, c.kv, c.feedforward});
}

}  // namespace

const ConfigSection<PdConfig>& pd_section() {
  static const ConfigSection<PdConfig> section = [] {
    ConfigSection<PdConfig> s;
    declare_model_key(s, &PdConfig::model, "Used for M̂, Ĝ.");
    s.boolean("feedforward", &PdConfig::feedforward, {"add the term M̂(q) q̈d"});
    s.pair("kp", &PdConfig::kp, NumberRange::positive(), {"Kp, a number (both joints) or `[k1, k2]` (diagonal)", "N·m/rad"}, true);
    s.pair("kv", &PdConfig::kv, NumberRange::positive(), {"Kv, likewise", "N·m·s/rad"}, true);
    return s;
  }();
  return section;
}

ControllerEntry pd_controller() {
  return controller_entry<PdConfig>("pd",
                                    "τ = −Kp e1 − Kv e2, plus M̂(q) q̈d when `feedforward` is on, plus the model's gravity "
                                    "compensation Ĝ(q) when the model has gravity. lib/fdcmac/control/pd_controller.hpp.",
                                    &pd_section, nullptr, &make);
}

}  // namespace fdcmac
