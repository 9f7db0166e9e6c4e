// Sweep expansion (lib/fdcmac/sweep): lists, ranges, zip, nested keys, cartesian order, run ids,
// and every malformed entry with a message naming file:line:column.
#include "fdcmac/experiment/sweep.hpp"
#include "fdcmac/control/computed_torque_config.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "test_util.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;

namespace {

Sweep expand(const std::string& text, const std::vector<std::string>& overrides = {}) {
  std::optional<Sweep> s = load_sweep_from_string(text, "s.yaml", "s", overrides);
  REQUIRE(s.has_value());
  return *s;
}

std::string expand_error(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    load_sweep_from_string(text, "s.yaml", "s", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  FAIL("expected a ConfigError for:\n" << text);
  return "";
}

std::vector<std::string> ids(const Sweep& s) {
  std::vector<std::string> out;
  for (const auto& r : s.runs) out.push_back(r.id);
  return out;
}

}  // namespace

TEST_CASE("sweep: a file without a sweep block is not a sweep", "[sweep]") {
  CHECK_FALSE(load_sweep_from_string("iterations: 2\n", "s.yaml", "s").has_value());
}

TEST_CASE("sweep: a list gives one run per value, in order, with the value applied", "[sweep]") {
  const Sweep s = expand("iterations: 2\nsweep:\n  controller.gain: [0.5, 1, 5]\n");
  REQUIRE(s.runs.size() == 3);
  CHECK(s.name == "s");
  CHECK(s.keys == std::vector<std::string>{"controller.gain"});
  CHECK(ids(s) == std::vector<std::string>{"gain=0.5", "gain=1", "gain=5"});
  CHECK(s.runs[0].config.controller.get<ComputedTorqueConfig>().gain == 0.5);
  CHECK(s.runs[1].config.controller.get<ComputedTorqueConfig>().gain == 1.0);
  CHECK(s.runs[2].config.controller.get<ComputedTorqueConfig>().gain == 5.0);
  for (const auto& r : s.runs) {
    CAPTURE(r.id);
    CHECK(r.config.iterations == 2);  // the rest of the file applies to every run
  }
  CHECK(s.runs[0].config.name == "s_gain-0.5");
  CHECK(is_safe_name(s.runs[0].config.name));
}

TEST_CASE("sweep: cartesian product in the order written, the first entry slowest", "[sweep]") {
  const Sweep s = expand("sweep:\n  arm.payload: [0, 1.5]\n  controller.gain: [0.5, 5]\n  controller.model: [real, nominal]\n");
  CHECK(ids(s) == std::vector<std::string>{
                      "payload=0,gain=0.5,model=real", "payload=0,gain=0.5,model=nominal",
                      "payload=0,gain=5,model=real", "payload=0,gain=5,model=nominal",
                      "payload=1.5,gain=0.5,model=real", "payload=1.5,gain=0.5,model=nominal",
                      "payload=1.5,gain=5,model=real", "payload=1.5,gain=5,model=nominal"});
  for (std::size_t i = 0; i < s.runs.size(); ++i) {
    CAPTURE(i);
    CHECK(s.runs[i].index == i);
    CHECK(s.runs[i].config.payload == (i < 4 ? 0.0 : 1.5));
    CHECK(s.runs[i].config.controller.get<ComputedTorqueConfig>().gain == ((i / 2) % 2 == 0 ? 0.5 : 5.0));
    CHECK(s.runs[i].config.controller.get<ComputedTorqueConfig>().model == (i % 2 == 0 ? ModelChoice::real : ModelChoice::nominal));
  }
}

TEST_CASE("sweep: a step range includes its end, and 0..2 step 0.25 lands on 2.0 exactly", "[sweep]") {
  const Sweep s = expand("sweep:\n  arm.payload: {from: 0, to: 2, step: 0.25}\n");
  REQUIRE(s.runs.size() == 9);
  for (std::size_t i = 0; i < 9; ++i) {
    CAPTURE(i);
    CHECK(s.runs[i].config.payload == 0.25 * static_cast<double>(i));  // all exact in binary
  }
  CHECK(s.runs.back().config.payload == 2.0);
  CHECK(s.runs.back().id == "payload=2");
}

TEST_CASE("sweep: range values are from + i·step, written as the decimal meant", "[sweep]") {
  const std::vector<double> v = range_values(0.0, 1.0, 0.1);
  REQUIRE(v.size() == 11);
  CHECK(v[3] == 0.3);  // 0 + 3·0.1 is 0.30000000000000004 in binary; the snap keeps 0.3
  CHECK(v[10] == 1.0);
  for (std::size_t i = 0; i < v.size(); ++i) {
    CAPTURE(i, v[i]);
    CHECK_THAT(v[i], Catch::Matchers::WithinAbs(0.1 * static_cast<double>(i), 1e-15));
  }
  CHECK(fmt::format("{}", v[7]) == "0.7");
  // from == to is one value.
  CHECK(range_values(2.0, 2.0, 0.5) == std::vector<double>{2.0});
  // A step that does not divide the interval is rejected.
  CHECK_THROWS_AS(range_values(0.0, 2.0, 0.3), std::invalid_argument);
  CHECK_THROWS_AS(range_values(0.0, 2.0, 0.0), std::invalid_argument);
  CHECK_THROWS_AS(range_values(0.0, 2.0, -0.5), std::invalid_argument);
}

TEST_CASE("sweep: a count range spaces count values evenly, both ends included", "[sweep]") {
  const Sweep s = expand("sweep:\n  controller.gain: {from: 0.5, to: 5, count: 4}\n");
  REQUIRE(s.runs.size() == 4);
  CHECK(ids(s) == std::vector<std::string>{"gain=0.5", "gain=2", "gain=3.5", "gain=5"});
  CHECK(s.runs[1].config.controller.get<ComputedTorqueConfig>().gain == 2.0);
  CHECK(s.runs[3].config.controller.get<ComputedTorqueConfig>().gain == 5.0);
  const std::vector<double> down = count_values(1.0, 0.0, 5);
  CHECK(down == std::vector<double>{1.0, 0.75, 0.5, 0.25, 0.0});
}

TEST_CASE("sweep: zip pairs lists element by element and is one factor of the product", "[sweep]") {
  const Sweep s = expand(
      "sweep:\n"
      "  arm.payload: [0, 1]\n"
      "  zip:\n"
      "    controller.type: [forward_cmac, computed_torque, computed_torque]\n"
      "    controller.gain: [0.5, 0.5, 5]\n");
  CHECK(s.keys == std::vector<std::string>{"arm.payload", "controller.type", "controller.gain"});
  CHECK(ids(s) == std::vector<std::string>{
                      "payload=0,type=forward_cmac,gain=0.5", "payload=0,type=computed_torque,gain=0.5",
                      "payload=0,type=computed_torque,gain=5", "payload=1,type=forward_cmac,gain=0.5",
                      "payload=1,type=computed_torque,gain=0.5", "payload=1,type=computed_torque,gain=5"});
  CHECK(s.runs[0].config.controller.type_name() == "forward_cmac");
  CHECK(s.runs[2].config.controller.get<ComputedTorqueConfig>().gain == 5.0);
  CHECK(s.runs[2].values == std::vector<std::string>{"0", "computed_torque", "5"});
  // Several zip groups as a list; a zip may hold a range.
  const Sweep g = expand(
      "sweep:\n  zip:\n    - {arm.payload: [0, 1], controller.model: [real, nominal]}\n"
      "    - {controller.gain: {from: 1, to: 2, count: 2}, iterations: [1, 2]}\n");
  CHECK(ids(g) == std::vector<std::string>{"payload=0,model=real,gain=1,iterations=1", "payload=0,model=real,gain=2,iterations=2",
                                           "payload=1,model=nominal,gain=1,iterations=1",
                                           "payload=1,model=nominal,gain=2,iterations=2"});
}

TEST_CASE("sweep: nested keys, as dotted paths or nested mappings, reach any config key", "[sweep]") {
  const Sweep dotted = expand("sweep:\n  task.center: [[0, 1.2], [0.05, 1.25]]\n  sim.control_period: [0.001, 0.002]\n");
  REQUIRE(dotted.runs.size() == 4);
  CHECK(dotted.runs[2].config.task.center == Vec2(0.05, 1.25));
  CHECK(dotted.runs[1].config.sim.control_period == 0.002);
  CHECK(dotted.runs[2].id == "center=0.05_1.25,control_period=0.001");
  CHECK(dotted.runs[2].values[0] == "[0.05, 1.25]");
  const Sweep nested = expand("sweep:\n  controller:\n    gain: [1, 2]\n    model: [real, nominal]\n");
  CHECK(nested.keys == std::vector<std::string>{"controller.gain", "controller.model"});
  CHECK(ids(nested) == std::vector<std::string>{"gain=1,model=real", "gain=1,model=nominal", "gain=2,model=real",
                                                "gain=2,model=nominal"});
  CHECK(nested.runs[3].config.controller.get<ComputedTorqueConfig>().model == ModelChoice::nominal);
}

TEST_CASE("sweep: run ids use full key paths where leaf names clash, and sanitised values", "[sweep]") {
  const Sweep s = expand("sweep:\n  arm.m2: [0.6]\n  model.m2: [0.5, 0.7]\n  controller.gain: [0.50]\n");
  CHECK(ids(s) == std::vector<std::string>{"arm.m2=0.6,model.m2=0.5,gain=0.5", "arm.m2=0.6,model.m2=0.7,gain=0.5"});
  CHECK(run_id_labels({"a.x", "b.x", "c.y"}) == std::vector<std::string>{"a.x", "b.x", "y"});
  CHECK(sanitise_id_part("[0, 1.2]") == "0_1.2");
  CHECK(sanitise_id_part("a/b c") == "a_b_c");
  CHECK(sanitise_id_part("-1.5e-06") == "-1.5e-06");
  CHECK(run_name("ch6", "payload=1.5,gain=0.5") == "ch6_payload-1.5_gain-0.5");
}

TEST_CASE("sweep: --set applies to every run, and may not touch a swept key", "[sweep]") {
  const Sweep s = expand("sweep:\n  controller.gain: [1, 2]\n", {"iterations=3"});
  CHECK(s.runs[1].config.iterations == 3);
  CHECK_THAT(expand_error("sweep:\n  controller.gain: [1, 2]\n", {"controller.gain=3"}),
             Contains("--set controller.gain=3: controller.gain is swept (sweep s.yaml:2:21)"));
  CHECK_THAT(expand_error("sweep:\n  controller.gain: [1, 2]\n", {"controller={gain: 3}"}), Contains("controller.gain is swept"));
  // The sweep block itself can come from --set.
  const Sweep from_set = expand("iterations: 1\n", {"sweep={controller.gain: [1, 2, 3]}"});
  CHECK(from_set.runs.size() == 3);
}

TEST_CASE("sweep: a bad swept value is reported at its place in the file", "[sweep]") {
  const std::string text = "iterations: 2\nsweep:\n  arm.payload: [0, -1]\n";
  const std::string e = expand_error(text);
  CHECK_THAT(e, StartsWith("sweep s.yaml:3:20 arm.payload=-1: arm.payload: expected a number >= 0, got '-1'"));
  // A range value: at the range.
  CHECK_THAT(expand_error("sweep:\n  arm.payload: {from: -1, to: 1, step: 1}\n"),
             StartsWith("sweep s.yaml:2:16 arm.payload=-1: arm.payload: expected a number >= 0"));
  CHECK_THAT(expand_error("sweep:\n  controller.type: [computed_torque, pid]\n"),
             StartsWith("sweep s.yaml:2:38 controller.type=pid: controller.type: expected one of"));
}

TEST_CASE("sweep: a run that a swept value makes invalid at a key of the file names that key's line:column",
          "[sweep]") {
  // Run 0 is valid; run 1's dt makes the file's control_period invalid: the error is at the
  // file's control_period (2:23), as a read of the file gives it, not at a copy's position.
  CHECK_THAT(expand_error("iterations: 1\nsim: {control_period: 0.002}\nsweep:\n  sim.dt: [0.001, 0.003]\n"),
             StartsWith("s.yaml:2:23: sim.control_period: expected a whole multiple of sim.dt = 0.003 s, got 0.002 s "
                        "(0.6666666666666666 steps) (in sweep run 'dt=0.003': sweep s.yaml:4:19 sim.dt=0.003)"));
}

TEST_CASE("sweep: invalid entries are rejected with file:line:col and a clear message", "[sweep]") {
  struct Case {
    const char* what;
    const char* yaml;
    const char* message;
  };
  const Case cases[] = {
      {"unknown key, with did-you-mean", "sweep:\n  controller.gian: [0.5, 5]\n",
       "sweep s.yaml:2:21 controller.gian=0.5: controller.gian: unknown key; did you mean 'gain'?"},
      {"unknown section", "sweep:\n  controler.gain: [0.5, 5]\n", "controler: unknown key; did you mean 'controller'?"},
      {"unknown section names the sweep value", "sweep:\n  controler.gain: [0.5, 5]\n",
       "sweep s.yaml:2:20 controler.gain=0.5: controler: unknown key; did you mean 'controller'?"},
      {"empty list", "sweep:\n  controller.gain: []\n",
       "s.yaml:2:20: sweep.controller.gain: expected a non-empty list of values, got an empty list"},
      {"step zero", "sweep:\n  arm.payload: {from: 0, to: 2, step: 0}\n",
       "s.yaml:2:39: sweep.arm.payload.step: expected a number > 0, got '0'"},
      {"step negative", "sweep:\n  arm.payload: {from: 0, to: 2, step: -0.25}\n",
       "s.yaml:2:39: sweep.arm.payload.step: expected a number > 0, got '-0.25'"},
      {"step misses the end", "sweep:\n  arm.payload: {from: 0, to: 2, step: 0.3}\n",
       "s.yaml:2:39: sweep.arm.payload.step: step 0.3 does not land on to = 2: from 0, 6 steps reach 1.8"},
      {"to below from", "sweep:\n  arm.payload: {from: 2, to: 0, step: 0.5}\n",
       "s.yaml:2:30: sweep.arm.payload.to: expected to >= from = 2 for a range with a step, got 0"},
      {"typo in a range key", "sweep:\n  arm.payload: {from: 0, to: 2, stpe: 0.5}\n", "sweep.arm.payload.step: a range needs step or count"},
      {"unknown range key", "sweep:\n  arm.payload: {from: 0, to: 2, step: 0.5, by: 1}\n",
       "s.yaml:2:44: sweep.arm.payload.by: unknown key"},
      {"range without to", "sweep:\n  arm.payload: {from: 0, step: 0.5}\n", "s.yaml:2:16: sweep.arm.payload.to: a range needs from and to"},
      {"step and count", "sweep:\n  arm.payload: {from: 0, to: 1, step: 0.5, count: 3}\n", "sweep.arm.payload.count: give step or count, not both"},
      {"count one", "sweep:\n  arm.payload: {from: 0, to: 1, count: 1}\n", "s.yaml:2:40: sweep.arm.payload.count: expected a whole number in [2,"},
      {"zip of unequal lengths", "sweep:\n  zip:\n    controller.type: [forward_cmac, computed_torque]\n    controller.gain: [0.5, 1, 5]\n",
       "s.yaml:4:22: sweep.zip.controller.gain: zip pairs values element by element, so its lists must have equal lengths: "
       "controller.type has 2 (s.yaml:3:22), controller.gain has 3 (s.yaml:4:22)"},
      {"zip repeating a pair", "sweep:\n  zip: {controller.type: [computed_torque, computed_torque], controller.gain: [1, 1]}\n",
       "s.yaml:2:8: sweep.zip: elements 0 and 1 of the zipped lists are the same (computed_torque, 1)"},
      {"empty zip", "sweep:\n  zip: {}\n", "s.yaml:2:8: sweep.zip: expected a non-empty mapping"},
      {"single value", "sweep:\n  controller.gain: 5\n", "s.yaml:2:20: sweep.controller.gain: expected a list of values or a range"},
      {"empty block", "iterations: 2\nsweep: {}\n", "s.yaml:2:8: sweep: expected at least one key to sweep"},
      {"null block", "iterations: 2\nsweep:\n", "sweep: expected at least one key to sweep"},
      {"a list block", "sweep: [1, 2]\n", "s.yaml:1:8: sweep: expected a mapping of key paths"},
      {"swept twice", "sweep:\n  controller.gain: [1, 2]\n  controller: {gain: [3]}\n",
       "s.yaml:3:22: sweep.controller.gain: controller.gain is swept twice (also at s.yaml:2:20)"},
      {"overlapping keys", "sweep:\n  task.center: [[0, 1.2]]\n  task: [{center: [0, 1.3]}]\n", "task and task.center (at s.yaml:2:16) overlap"},
      {"name", "sweep:\n  name: [a, b]\n", "s.yaml:2:9: sweep.name: name cannot be swept"},
      {"bad key path", "sweep:\n  controller..gain: [1]\n", "s.yaml:2:3: sweep.controller..gain: expected a config key path"},
      {"duplicate value", "sweep:\n  controller.gain: [1, 2, 1.0]\n", "s.yaml:2:27: sweep.controller.gain[2]: value 1 is listed twice"},
      {"duplicate key in the block", "sweep:\n  controller.gain: [1]\n  controller.gain: [2]\n", "s.yaml:3:3: sweep.controller.gain: duplicate key"},
      {"the rest of the file is checked too", "iterations: 0\nsweep:\n  controller.gain: [1]\n", "s.yaml:1:13: iterations: expected a whole number"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.what, c.yaml);
    CHECK_THAT(expand_error(c.yaml), Contains(c.message));
  }
}

TEST_CASE("reliability: each sweep run parses the experiment without the sweep block, errors keep their line:column",
          "[reliability][sweep]") {
  // 2 000 explicit values: each run used to re-parse the whole text, lists included (quadratic).
  std::string values;
  for (int i = 1; i <= 2000; ++i) values += fmt::format("{}{}", i > 1 ? ", " : "", i);
  const std::string text = "iterations: 1\nsweep:\n  controller.gain:\n    [" + values + "]\n"
                           "  # a comment in the block\n\ncontroller: {type: computed_torque}\n";
  const Sweep s = expand(text);
  REQUIRE(s.runs.size() == 2000);
  CHECK(s.runs[1999].values[0] == "2000");
  CHECK(s.runs[1999].config.controller.type().name == std::string("computed_torque"));
  // A bad key after the block is reported at its own line (7), as in the file.
  CHECK_THAT(expand_error("iterations: 1\nsweep:\n  controller.gain: [1, 2]\n\n# note\n\ncontroller: {type: nope}\n"),
             Contains("s.yaml:7:"));
  // A flow-style document cannot be cut: it is parsed whole, and still works.
  CHECK(expand("{iterations: 1, sweep: {controller.gain: [1, 2]}}").runs.size() == 2);
}
