// control/controller_registry.hpp and each control/<type>_config: every registered controller
// reads, checks, writes and builds from its own declarations.
#include "fdcmac/control/controller_registry.hpp"

#include <map>
#include <set>

#include <catch2/catch.hpp>

#include "fdcmac/control/adaptive_computed_torque.hpp"
#include "fdcmac/control/computed_torque.hpp"
#include "fdcmac/control/forward_cmac.hpp"
#include "fdcmac/control/ilc_config.hpp"
#include "fdcmac/control/pd_controller.hpp"
#include "fdcmac/control/slotine_li.hpp"
#include "fdcmac/experiment/experiment_config.hpp"
#include "test_util.hpp"
#include "fdcmac/control/adaptive_ct_config.hpp"
#include "fdcmac/control/computed_torque_config.hpp"
#include "fdcmac/control/forward_cmac_config.hpp"
#include "fdcmac/control/pd_config.hpp"
#include "fdcmac/control/slotine_li_config.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;

namespace {

ExperimentConfig parse(const std::string& text) { return parse_experiment(YamlDocument::from_string(text, "c.yaml"), "c"); }

std::string error_of(const std::string& text) {
  return test::config_error_of([&] { parse(text); });
}

// One config per type with every one of its keys away from the default.
const std::map<std::string, std::string> kNonDefault{
    {"computed_torque", "controller: {type: computed_torque, gain: 3, model: nominal, feedforward: false}\n"},
    {"forward_cmac",
     "controller:\n  type: forward_cmac\n  gain: 2\n  model: nominal\n  feedforward: false\n  method: 1\n  g1: [[3, 0], [0, 4]]\n"
     "  alpha: 0.5\n  beta: [0.1, 0.2, 0.3, 0.4, 0.5]\n  nu: 0.01\n  gamma: 2\n  lyapunov_q: 2\n  pd_floor: 0.02\n  leakage: active\n"
     "  cmac_f_prior: model\n  cmac_m: {inputs: [q2, dq1], domain: {dq1: [-2, 2]}, cells: {q2: 12}, layers: 8, table_size: 4096,"
     " e_modification: 0.1, deadzone: 0.001, smoothing: 3}\n  cmac_f: {inputs: [q1], cells: 5, layers: 4, hashed: false}\n"},
    {"pd", "controller: {type: pd, model: nominal, feedforward: false, kp: [50, 30], kv: 7}\n"},
    {"slotine_li", "controller: {type: slotine_li, model: nominal, lambda: 2, kd: [4, 5], adaptation: [1, 2, 3, 4, 5], param_floor: 0.5}\n"},
    {"adaptive_ct", "controller: {type: adaptive_ct, gain: 5, model: nominal, feedforward: false, psi: 2, adaptation: 7, param_floor: 0.3}\n"},
    {"ilc",
     "controller: {type: ilc, feedback: pd, model: nominal, feedforward: false, gain: 2, kp: [50, 30], kv: 7, learning_p: [2, 3], "
     "learning_d: 0.5, learning_shift: 0.003, q_filter: moving_average, q_half_window: 0.02}\n"},
};

}  // namespace

TEST_CASE("controller registry: the types, in order, each once, the first the default", "[config][registry]") {
  std::vector<std::string> names;
  for (const auto& e : controller_registry()) names.push_back(e.name);
  CHECK(names == std::vector<std::string>{"computed_torque", "forward_cmac", "pd", "slotine_li", "adaptive_ct", "ilc"});
  CHECK(ExperimentConfig{}.controller.type_name() == "computed_torque");
  ControllerSection s;
  CHECK_THROWS_AS(s.select("pid"), std::invalid_argument);
}

TEST_CASE("controller registry: every type's resolved config parses back to the same config", "[config][registry]") {
  for (const auto& e : controller_registry()) {
    for (const std::string& text : {"controller: {type: " + e.name + "}\n", kNonDefault.at(e.name)}) {
      CAPTURE(e.name, text);
      const ExperimentConfig a = parse(text);
      CHECK(a.controller.type_name() == e.name);
      const std::string yaml = to_yaml(a);
      const ExperimentConfig b = parse(yaml);
      CHECK(b.controller.type_name() == e.name);
      CHECK(to_yaml(b) == yaml);
    }
  }
  // The non-default values did arrive (each read into its own type's struct).
  CHECK(parse(kNonDefault.at("computed_torque")).controller.get<ComputedTorqueConfig>().gain == 3.0);
  const ForwardCmacConfig f = parse(kNonDefault.at("forward_cmac")).controller.get<ForwardCmacConfig>();
  CHECK(f.leakage == Leakage::active);
  CHECK(f.cmac_f_prior == CmacFPrior::model);
  CHECK(f.g2 == 2.0 * Mat2::Identity());  // gain·I, g2 not given
  CHECK(f.gamma == std::array<double, 5>{2, 2, 2, 2, 2});
  CHECK(f.cmac_f.hashed == false);
  CHECK(parse(kNonDefault.at("slotine_li")).controller.get<SlotineLiConfig>().kd == Vec2(4.0, 5.0));
  CHECK(parse(kNonDefault.at("adaptive_ct")).controller.get<AdaptiveCtConfig>().param_floor == 0.3);
  const IlcConfig ilc = parse(kNonDefault.at("ilc")).controller.get<IlcConfig>();
  CHECK(ilc.feedback == IlcFeedback::pd);
  CHECK(ilc.learning_p == Vec2(2.0, 3.0));
  CHECK(ilc.q_filter == QFilterKind::moving_average);
  CHECK(ilc.q_half_window == 0.02);
}

TEST_CASE("controller registry: an unknown key under a registered controller is refused with a suggestion", "[config][registry]") {
  CHECK_THAT(error_of("controller: {type: pd, kpp: 5}\n"), Contains("c.yaml:1:24: controller.kpp: unknown key; did you mean 'kp'?"));
  CHECK_THAT(error_of("controller:\n  type: forward_cmac\n  cmac_f: {tablesize: 5}\n"),
             Contains("c.yaml:3:12: controller.cmac_f.tablesize: unknown key; did you mean 'table_size'?"));
}

TEST_CASE("controller registry: a wrong type and a value out of range name the key of the controller that declares it", "[config][registry]") {
  CHECK_THAT(error_of("controller: {type: slotine_li, lambda: fast}\n"),
             Contains("c.yaml:1:40: controller.lambda: expected a number > 0, got 'fast'"));
  CHECK_THAT(error_of("controller: {type: adaptive_ct, param_floor: 2}\n"),
             Contains("controller.param_floor: expected a number in (0, 1), got '2'"));
  CHECK_THAT(error_of("controller: {type: forward_cmac, leakage: some}\n"),
             Contains("controller.leakage: expected one of whole, active, got 'some'"));
  CHECK_THAT(error_of("controller: {type: pd, kv: [1, 2, 3]}\n"),
             Contains("controller.kv: expected a number > 0 (both joints) or a list of 2 such numbers, got a list of 3"));
}

TEST_CASE("controller registry: keys of an inactive type are checked but inert", "[config][registry]") {
  CHECK_THAT(error_of("controller: {type: computed_torque, kp: -1}\n"), Contains("controller.kp: expected a number > 0"));
  CHECK_THAT(error_of("controller: {type: pd, alpha: -1}\n"), Contains("controller.alpha: expected a number >= 0"));
  const ExperimentConfig c = parse("controller: {type: computed_torque, kp: 5, lambda: 2, method: 1}\n");
  const std::string yaml = to_yaml(c);
  CHECK(yaml.find("kp:") == std::string::npos);
  CHECK(yaml.find("lambda:") == std::string::npos);
  CHECK(yaml.find("method:") == std::string::npos);
  CHECK(dynamic_cast<ComputedTorque*>(c.controller.make(c.controller_setting()).get()) != nullptr);
}

TEST_CASE("controller registry: type, gain, model and feedforward are recorded for every type", "[config][registry]") {
  // pd and slotine_li do not use gain; it is still recorded, with the value given.
  for (const char* type : {"pd", "slotine_li"}) {
    CAPTURE(type);
    const std::string yaml = to_yaml(parse(std::string("controller: {type: ") + type + ", gain: 3}\n"));
    CHECK_THAT(yaml, Contains(std::string("controller:\n  type: ") + type + "\n  gain: 3\n  model: real\n  feedforward: true\n"));
  }
}

TEST_CASE("controller registry: a key declared by several types is one key with one default and one range", "[config][registry]") {
  std::map<std::string, std::pair<std::string, std::string>> seen;  // key -> (default, range)
  std::set<std::string> shared;
  for (const auto& e : controller_registry()) {
    for (const auto& row : e.docs()) {
      auto [it, first] = seen.emplace(row.key, std::make_pair(row.default_text, row.range));
      if (first) continue;
      shared.insert(row.key);
      CAPTURE(e.name, row.key);
      CHECK(it->second.first == row.default_text);
      CHECK(it->second.second == row.range);
    }
  }
  CHECK(shared == std::set<std::string>{"controller.gain", "controller.model", "controller.feedforward", "controller.adaptation",
                                        "controller.param_floor", "controller.link_adaptation", "controller.kp", "controller.kv"});
  for (const auto& key : kControllerKeysForEveryType) CHECK(seen.count("controller." + key) == 1);
}

TEST_CASE("controller registry: each type builds its own controller from the setting", "[config][registry]") {
  ExperimentConfig cfg;
  cfg.payload = 1.0;
  const std::map<std::string, std::function<bool(Controller*)>> is{
      {"computed_torque", [](Controller* c) { return dynamic_cast<ComputedTorque*>(c) != nullptr; }},
      {"forward_cmac", [](Controller* c) { return dynamic_cast<ForwardCmac*>(c) != nullptr; }},
      {"pd", [](Controller* c) { return dynamic_cast<PdController*>(c) != nullptr; }},
      {"slotine_li", [](Controller* c) { return dynamic_cast<SlotineLi*>(c) != nullptr; }},
      {"adaptive_ct", [](Controller* c) { return dynamic_cast<AdaptiveComputedTorque*>(c) != nullptr; }},
      {"ilc", [](Controller* c) { return dynamic_cast<IlcController*>(c) != nullptr; }},
  };
  for (const auto& e : controller_registry()) {
    CAPTURE(e.name);
    cfg.controller.select(e.name);
    CHECK(is.at(e.name)(cfg.controller.make(cfg.controller_setting()).get()));
  }
  // The setting: the plant's arm carries the payload, the nominal model does not.
  const ControllerSetting s = cfg.controller_setting();
  CHECK(s.plant.m2 == 1.6);
  CHECK(s.nominal.m2 == 0.6);
  CHECK(controller_model(ModelChoice::real, s).params().m2 == 1.6);
  CHECK(controller_model(ModelChoice::nominal, s).params().m2 == 0.6);
}
