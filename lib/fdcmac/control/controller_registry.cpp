#include "fdcmac/control/controller_registry.hpp"

#include <algorithm>
#include <stdexcept>

#include <fmt/format.h>

namespace fdcmac {

// The one registration list, in `controller.type` order: X(name) registers the controller whose
// control/<name>_config.cpp defines `ControllerEntry <name>_controller()`, declared only here. One
// line per controller, because a static library drops self-registering objects at link time.
#define FDCMAC_CONTROLLERS(X) \
  X(computed_torque)          \
  X(forward_cmac)             \
  X(pd)                       \
  X(slotine_li)               \
  X(adaptive_ct)              \
  X(ilc)

#define FDCMAC_DECLARE_CONTROLLER(name) ControllerEntry name##_controller();
FDCMAC_CONTROLLERS(FDCMAC_DECLARE_CONTROLLER)
#undef FDCMAC_DECLARE_CONTROLLER

namespace {

// The entry of controller.type `name`.
ControllerEntry named(ControllerEntry e, const char* name) {
  e.name = name;
  return e;
}

}  // namespace

const std::vector<ControllerEntry>& controller_registry() {
#define FDCMAC_REGISTER_CONTROLLER(name) named(name##_controller(), #name),
  static const std::vector<ControllerEntry> registry{FDCMAC_CONTROLLERS(FDCMAC_REGISTER_CONTROLLER)};
#undef FDCMAC_REGISTER_CONTROLLER
  return registry;
}

Arm controller_model(ModelChoice choice, const ControllerSettingT<Arm>& setting) {
  return Arm(choice == ModelChoice::real ? setting.plant : setting.nominal);
}

std::unique_ptr<ArmDynamics> controller_model(ModelChoice choice, const ControllerSettingT<ArmDynamics>& setting) {
  return (choice == ModelChoice::real ? setting.plant : setting.nominal)->with_payload(0.0);
}

ControllerSection::ControllerSection() {
  for (const auto& e : controller_registry()) configs_.push_back(e.make_default());
}

ControllerSection::ControllerSection(const ControllerSection& other) : active_(other.active_) {
  for (const auto& c : other.configs_) configs_.push_back(c->clone());
}

ControllerSection& ControllerSection::operator=(const ControllerSection& other) {
  if (this != &other) *this = ControllerSection(other);
  return *this;
}

void ControllerSection::select(const std::string& name) {
  const auto& registry = controller_registry();
  for (std::size_t i = 0; i < registry.size(); ++i) {
    if (registry[i].name == name) {
      active_ = i;
      return;
    }
  }
  throw std::invalid_argument("ControllerSection::select: unknown controller.type '" + name + "'");
}

void ControllerSection::read(MapReader& ctl, double control_period, int joints, bool described) {
  const auto& registry = controller_registry();
  std::vector<std::string> names;
  for (const auto& e : registry) names.push_back(e.name);
  select(ctl.choice("type", type_name(), names));
  for (std::size_t i = 0; i < registry.size(); ++i) {
    configs_[i]->described = described;
    configs_[i]->set_joints(joints);
    registry[i].read(ctl, *configs_[i], control_period, i == active_);
  }
}

void ControllerSection::write(std::string& out) const {
  const auto& registry = controller_registry();
  out += "controller:\n";
  out += fmt::format("  type: {}\n", type_name());
  auto for_every_type = [](const std::string& key) {
    return std::find(kControllerKeysForEveryType.begin(), kControllerKeysForEveryType.end(), key) !=
           kControllerKeysForEveryType.end();
  };
  for (const auto& key : kControllerKeysForEveryType) {
    // The selected type's value, or that of the first type that declares the key.
    std::size_t from = active_;
    for (std::size_t i = 0; i < registry.size() && !registry[from].declares(key); ++i) from = i;
    registry[from].write(*configs_[from], out, [&key](const std::string& k) { return k == key; });
  }
  type().write(*configs_[active_], out, [&](const std::string& k) { return !for_every_type(k); });
}

}  // namespace fdcmac
