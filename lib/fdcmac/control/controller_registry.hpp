// Controllers by name (`controller.type`). Each controller owns its config struct, the
// declarations of its keys and its factory, in control/<name>_config.{hpp,cpp}; the registry
// (controller_registry.cpp) is the one list of them, so adding a controller touches one line
// outside its own files. Every registered config is read from the one `controller:` section —
// a sweep may vary controller.type, so every key is checked — but only the selected type's is
// used and written.
#pragma once

#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include "fdcmac/control/controller.hpp"
#include "fdcmac/model/arm_dynamics.hpp"
#include "fdcmac/io/config_schema.hpp"
#include "fdcmac/model/arm.hpp"

namespace fdcmac {

// What a factory needs from the experiment, so control/ does not depend on experiment/, one
// template on the arm model type (model/arm_model.hpp): the real plant's arm (payload included),
// the controller's nominal model (the `model:` section) and Tc. The two-link arm's are its
// parameters by value; a chain's are its dynamics, from which the factory takes its own copy.
template <class Model>
struct ControllerSettingT {
  using Handle = std::conditional_t<std::is_same_v<Model, Arm>, ArmParams, const ArmDynamics*>;
  Handle plant{};
  Handle nominal{};
  double control_period = 1e-3;  // s: Tc
};
using ControllerSetting = ControllerSettingT<Arm>;

// `controller.model`: the masses of the controller's model.
enum class ModelChoice { real, nominal };
// The controller's own copy of the model `choice` names: "real" (ch. 6.1), the plant's true
// masses, payload included; "nominal" (ch. 6.2), the model's. The two-link arm by value, a
// chain's copy without payload (its solvers keep workspaces).
template <class Model>
using ModelCopy = std::conditional_t<std::is_same_v<Model, Arm>, Arm, std::unique_ptr<ArmDynamics>>;
Arm controller_model(ModelChoice choice, const ControllerSettingT<Arm>& setting);
std::unique_ptr<ArmDynamics> controller_model(ModelChoice choice, const ControllerSettingT<ArmDynamics>& setting);
// Declares `model` in a controller's section; `uses` says what that controller takes from it.
template <class C>
void declare_model_key(ConfigSection<C>& s, ModelChoice C::*member, const std::string& uses) {
  s.choice("model", member, {{"real", ModelChoice::real}, {"nominal", ModelChoice::nominal}},
           {"`real`: the plant's masses (payload included); `nominal`: the `model` block. " + uses});
}

// Base of every controller's config struct.
struct ControllerConfig {
  virtual ~ControllerConfig() = default;
  virtual std::unique_ptr<ControllerConfig> clone() const = 0;
  // The arm's joint count (issue 15), set before the keys are read: context, not a key. A config
  // whose defaults or checks depend on it (forward_cmac's network inputs) overrides this.
  virtual void set_joints(int n) { joints = n; }
  int joints = 2;
  // The arm kind, likewise context: true for an arm from arm.description (any joint count,
  // two_link.urdf too), false for the closed-form two-link arm. Keys of one kind's law only are
  // refused on the other and not written.
  bool described = false;
};
template <class C>
struct ControllerConfigBase : ControllerConfig {
  std::unique_ptr<ControllerConfig> clone() const override { return std::make_unique<C>(static_cast<const C&>(*this)); }
};

// A controller's factory on arm model type Model: its config (the registered struct) and the setting.
template <class Model>
using ControllerFactory = std::function<std::unique_ptr<ControllerT<Model>>(const ControllerConfig&, const ControllerSettingT<Model>&)>;

// A registered controller, type-erased (built by controller_entry below).
struct ControllerEntry {
  std::string name;  // its controller.type (the registry's name of it)
  std::string doc;   // a paragraph for docs/config.md
  std::function<std::unique_ptr<ControllerConfig>()> make_default;
  // Reads its keys of `controller:` and checks the rules that hold for any type; with `active`
  // also those that hold only when it runs (e.g. Hurwitz gains).
  std::function<void(MapReader&, ControllerConfig&, double control_period, bool active)> read;
  std::function<void(const ControllerConfig&, std::string& out, const std::function<bool(const std::string&)>& include)> write;
  std::function<std::vector<KeyDoc>()> docs;  // its keys' rows, "controller." + key
  std::function<bool(const std::string&)> declares;
  // The law on each arm model type (factory<Model>() names them): `make_two_link` on the
  // closed-form two-link arm, `make_chain` on a chain (arm.description); every controller has both.
  ControllerFactory<Arm> make_two_link;
  ControllerFactory<ArmDynamics> make_chain;
  template <class Model>
  const ControllerFactory<Model>& factory() const {
    if constexpr (std::is_same_v<Model, Arm>) {
      return make_two_link;
    } else {
      return make_chain;
    }
  }
};

// Binds a config struct C, the declarations of its keys (`declare` builds its section once), its
// cross-key checks and its factory: one function template on the model type, passed as its
// instantiations (`&make<Arm>, &make<ArmDynamics>`).
template <class C>
ControllerEntry controller_entry(std::string doc, void (*declare)(ConfigSection<C>&),
                                 void (*check)(MapReader&, const C&, double control_period, bool active),
                                 std::unique_ptr<ControllerT<Arm>> (*make)(const C&, const ControllerSettingT<Arm>&),
                                 std::unique_ptr<ControllerT<ArmDynamics>> (*make_chain)(const C&, const ControllerSettingT<ArmDynamics>&)) {
  const auto section = std::make_shared<const ConfigSection<C>>(declare);
  ControllerEntry e;
  e.doc = std::move(doc);
  e.make_default = [] { return std::make_unique<C>(); };
  e.read = [section, check](MapReader& r, ControllerConfig& c, double tc, bool active) {
    C& config = static_cast<C&>(c);
    section->read(r, config);
    if (check != nullptr) check(r, config, tc, active);
  };
  e.write = [section](const ControllerConfig& c, std::string& out, const std::function<bool(const std::string&)>& include) {
    section->write(static_cast<const C&>(c), "  ", out, include);
  };
  e.docs = [section] { return section->docs("controller.", C{}); };
  e.declares = [section](const std::string& key) { return section->declares(key); };
  e.make_two_link = [make](const ControllerConfig& c, const ControllerSettingT<Arm>& s) { return make(static_cast<const C&>(c), s); };
  e.make_chain = [make_chain](const ControllerConfig& c, const ControllerSettingT<ArmDynamics>& s) {
    return make_chain(static_cast<const C&>(c), s);
  };
  return e;
}

// Every controller, in the order `controller.type` lists them; the first is the default type.
const std::vector<ControllerEntry>& controller_registry();

// Keys every resolved config records whatever the type (the thesis's config.yaml always had
// them), right after `type`: written from the selected type's config, or from the first
// registered controller that declares the key when the selected one does not use it.
inline const std::vector<std::string> kControllerKeysForEveryType{"gain", "model", "feedforward"};

// The `controller:` section as configured: the selected type and every registered config.
class ControllerSection {
 public:
  ControllerSection();  // the first type, every config at its defaults
  ControllerSection(const ControllerSection& other);
  ControllerSection& operator=(const ControllerSection& other);
  ControllerSection(ControllerSection&&) = default;
  ControllerSection& operator=(ControllerSection&&) = default;

  const ControllerEntry& type() const { return controller_registry()[active_]; }
  const std::string& type_name() const { return type().name; }
  // Throws std::invalid_argument for a name that is not registered.
  void select(const std::string& name);

  // The config of controller C (selected or not); std::logic_error if C is not registered.
  template <class C>
  C& get() {
    for (auto& c : configs_) {
      if (auto* p = dynamic_cast<C*>(c.get())) return *p;
    }
    throw std::logic_error("ControllerSection::get: controller config not registered");
  }
  template <class C>
  const C& get() const {
    return const_cast<ControllerSection*>(this)->get<C>();
  }

  // Reads `type` and every registered controller's keys from `ctl` (no finish()), for an arm of
  // `joints` joints (each config's set_joints first), from a description or not (`described`).
  void read(MapReader& ctl, double control_period, int joints = 2, bool described = false);
  // "controller:\n  type: …" and the selected type's keys, as the resolved config has them.
  void write(std::string& out) const;
  // The selected type's law on arm model type Model.
  template <class Model>
  std::unique_ptr<ControllerT<Model>> make(const ControllerSettingT<Model>& setting) const {
    return type().factory<Model>()(*configs_[active_], setting);
  }

 private:
  std::size_t active_ = 0;
  std::vector<std::unique_ptr<ControllerConfig>> configs_;  // one per registry entry, same order
};

}  // namespace fdcmac
