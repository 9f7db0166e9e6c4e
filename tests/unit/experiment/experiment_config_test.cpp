#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/control/adaptive_ct_config.hpp"
#include "fdcmac/control/computed_torque_config.hpp"
#include "fdcmac/control/forward_cmac_config.hpp"
#include "fdcmac/control/pd_config.hpp"
#include "fdcmac/control/slotine_li_config.hpp"

#include <filesystem>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "test_util.hpp"
#include "test_paths.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;

namespace {

ExperimentConfig parse_text(const std::string& text) {
  return parse_experiment(YamlDocument::from_string(text, "bad.yaml"), "bad");
}

// A bad config and the part of its error message that must appear.
struct Case {
  const char* what;
  const char* yaml;
  const char* message;
};

template <std::size_t N>
void check_messages(const Case (&cases)[N]) {
  for (const Case& c : cases) {
    CAPTURE(c.what, c.yaml);
    std::string message = "<no error>";
    try {
      parse_text(c.yaml);
    } catch (const ConfigError& e) {
      message = e.what();
    }
    CHECK_THAT(message, Contains(c.message));
  }
}

}  // namespace

TEST_CASE("experiment config: an empty file gives the SPEC defaults", "[config]") {
  const ExperimentConfig c = parse_text("");
  CHECK(c.name == "bad");
  CHECK(c.iterations == 50);
  CHECK(c.closed_form().arm.m1 == 0.6);
  CHECK(c.closed_form().arm.m2 == 0.6);
  CHECK(c.closed_form().arm.l1 == 1.0);
  CHECK(c.closed_form().arm.l2 == 1.0);
  CHECK(c.payload == 0.0);
  CHECK(c.closed_form().model.m2 == 0.6);
  CHECK(c.task.center == Vec2(0.0, 1.2));
  CHECK(c.task.side == 0.2);
  CHECK(c.task.accel == 0.1);
  CHECK(c.task.section_time == 1.0);
  CHECK(c.task.counter_clockwise);
  CHECK(c.sim.dt == 1e-3);
  CHECK(c.sim.control_period == 1e-3);
  CHECK(c.controller.type_name() == "computed_torque");
  CHECK(c.controller.get<ComputedTorqueConfig>().feedforward);
  CHECK(c.traced_iterations() == std::vector<int>{1, 50});
}

TEST_CASE("experiment config: payload adds to the plant's m2 only, and model follows arm", "[config]") {
  const ExperimentConfig c = parse_text("arm: {m2: 2.0, payload: 1.5}\n");
  CHECK(c.plant().m2 == 3.5);
  CHECK(c.closed_form().model.m2 == 2.0);  // [E6]: the nominal m2 excludes the payload
  const ExperimentConfig d = parse_text("arm: {payload: 1.0}\nmodel: {m2: 0.9}\n");
  CHECK(d.closed_form().model.m2 == 0.9);
  CHECK(d.plant().m2 == 1.6);
}

TEST_CASE("experiment config: side, accel and section time — any two determine the third", "[config]") {
  CHECK(parse_text("task: {side: 0.4}\n").task.accel == 0.2);
  CHECK(parse_text("task: {accel: 0.05}\n").task.side == 0.1);
  CHECK(parse_text("task: {section_time: 2.0}\n").task.side == 0.8);  // 2·0.1·2²
}

TEST_CASE("experiment config: the resolved config parses back to itself", "[config]") {
  const std::string text =
      "name: rt\niterations: 7\narm: {m1: 0.7, m2: 0.55, l1: 0.9, l2: 1.1, payload: 0.25}\nmodel: {m1: 0.6, m2: 0.6}\n"
      "task: {center: [0.05, 1.15], side: 0.1, section_time: 1.5, direction: cw}\n"
      "sim: {dt: 0.0005, control_period: 0.002, max_joint_speed: 20, max_torque: 500}\n"
      "controller: {gain: 2.5, model: nominal, feedforward: false}\n"
      "output: {trace_iterations: [2, -1, 3], trace_stride: 4}\n";
  const ExperimentConfig a = parse_experiment(YamlDocument::from_string(text, "rt.yaml"), "rt");
  const std::string yaml = to_yaml(a);
  const ExperimentConfig b = parse_experiment(YamlDocument::from_string(yaml, "resolved.yaml"), "other");
  CHECK(to_yaml(b) == yaml);
  CHECK(b.name == "rt");
  CHECK(b.closed_form().arm.l2 == 1.1);
  CHECK(b.payload == 0.25);
  CHECK(b.task.accel == a.task.accel);
  CHECK_FALSE(b.task.counter_clockwise);
  CHECK(b.control_every() == 4);
  CHECK(b.controller.get<ComputedTorqueConfig>().model == ModelChoice::nominal);
  CHECK_FALSE(b.controller.get<ComputedTorqueConfig>().feedforward);
  CHECK(b.traced_iterations() == std::vector<int>{2, 3, 7});
}

TEST_CASE("experiment config: bad input gets a precise message", "[config]") {
  const Case cases[] = {
      {"unknown key", "iterations: 5\nfoo: 1\n", "bad.yaml:2:1: foo: unknown key"},
      {"typo'd key", "controller:\n  gian: 5\n", "bad.yaml:2:3: controller.gian: unknown key; did you mean 'gain'?"},
      {"typo'd block", "contoller: {gain: 5}\n", "contoller: unknown key; did you mean 'controller'?"},
      {"duplicate key", "arm:\n  m1: 1\n  m1: 2\n", "bad.yaml:3:3: arm.m1: duplicate key (first given at line 2)"},
      {"wrong type", "iterations: many\n", "bad.yaml:1:13: iterations: expected a whole number in [1, 100000], got 'many'"},
      {"fractional iterations", "iterations: 2.5\n", "iterations: expected a whole number"},
      {"negative mass", "arm: {m1: -0.6}\n", "bad.yaml:1:11: arm.m1: expected a number > 0, got '-0.6'"},
      {"negative payload", "arm: {payload: -1}\n", "arm.payload: expected a number >= 0, got '-1'"},
      {"dt zero", "sim: {dt: 0}\n", "sim.dt: expected a number in (0, 1], got '0'"},
      {"dt negative", "sim: {dt: -0.001}\n", "sim.dt: expected a number in (0, 1]"},
      {"Tc not a multiple of dt", "sim: {dt: 0.001, control_period: 0.0025}\n",
       "sim.control_period: expected a whole multiple of sim.dt = 0.001 s, got 0.0025 s"},
      {"Tc below dt", "sim: {dt: 0.002, control_period: 0.001}\n", "sim.control_period: expected a whole multiple"},
      {"dt not dividing the lap", "sim: {dt: 0.007, control_period: 0.007}\n", "sim.dt: expected a step that divides the lap time 12 s"},
      {"unreachable square", "task: {center: [0.0, 3.0]}\n", "bad.yaml:1:16: task.center: SquareTask: side 0 of the square is not trackable"},
      {"inconsistent side", "task: {side: 0.3, accel: 0.1}\n", "task.side: a side of 0.3 m does not match accel = 0.1"},
      {"bad direction", "task: {direction: ccww}\n", "task.direction: expected one of ccw, cw, got 'ccww'; did you mean 'ccw'?"},
      {"bad center length", "task: {center: [1]}\n", "task.center: expected a list of 2 numbers"},
      {"bad controller type", "controller: {type: pid}\n", "controller.type: expected one of computed_torque"},
      {"bad model choice", "controller: {model: exact}\n", "controller.model: expected one of real, nominal, got 'exact'"},
      {"bad boolean", "controller: {feedforward: maybe}\n", "controller.feedforward: expected true or false, got 'maybe'"},
      {"zero gain", "controller: {gain: 0}\n", "controller.gain: expected a number > 0"},
      {"trace lap 0", "output: {trace_iterations: [0]}\n", "output.trace_iterations: expected laps numbered from 1"},
      {"no trace lap", "output: {trace_iterations: []}\n", "bad.yaml:1:28: output.trace_iterations: expected a non-empty list, each a whole number in [-50, 50], got an empty list"},
      {"trace lap too large", "iterations: 3\noutput: {trace_iterations: [4]}\n", "output.trace_iterations[0]: expected a whole number in [-3, 3]"},
      {"block not a map", "arm: 5\n", "bad.yaml:1:6: arm: expected a mapping of keys, got '5'"},
      {"unsafe name", "name: ../x\n", "name: expected letters, digits"},
      {"malformed YAML", "arm: {m1: 1\n", "bad.yaml:"},
  };
  check_messages(cases);
}

TEST_CASE("experiment config: --set overrides are validated like the file", "[config]") {
  test::TempDir dir("config");
  const std::string path = dir.file("base.yaml");
  test::write_text(path, "iterations: 3\ncontroller: {gain: 0.5}\n");
  CHECK(load_experiment(path, {"controller.gain=5"}).controller.get<ComputedTorqueConfig>().gain == 5.0);
  CHECK(load_experiment(path).name == "base");  // default name: the file's stem
  auto error_of = [](const std::string& file, const std::vector<std::string>& overrides) {
    try {
      load_experiment(file, overrides);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("<no error>");
  };
  CHECK_THAT(error_of(path, {"controller.gian=5"}),
             Contains("--set controller.gian=5: controller.gian: unknown key; did you mean 'gain'?"));
  CHECK_THAT(error_of(path, {"sim.dt=-1"}), Contains("--set sim.dt=-1: sim.dt: expected a number in (0, 1]"));
  // A section the override itself created is traced to it, and letters left out are suggested.
  CHECK_THAT(error_of(path, {"contrl.gain=1"}),
             Contains("--set contrl.gain=1: contrl: unknown key; did you mean 'controller'?"));
  CHECK_THAT(error_of(path, {"controller.cmac_x.deadzone=1"}),
             Contains("--set controller.cmac_x.deadzone=1: controller.cmac_x: unknown key"));
  CHECK_THAT(error_of(dir.file("missing.yaml"), {}), Contains("missing.yaml: cannot open config file"));
}

TEST_CASE("experiment config: forward_cmac presets, overrides and networks", "[config]") {
  const ExperimentConfig m1 = parse_text("controller: {type: forward_cmac, method: 1}\n");
  CHECK(m1.controller.get<ForwardCmacConfig>().beta == std::array<double, 5>{0.5, 0.5, 0.5, 1.0, 1.0});  // Table 4.1
  CHECK(m1.controller.get<ForwardCmacConfig>().nu == std::array<double, 5>{0.5, 0.5, 0.5, 0.5, 0.5});
  CHECK(m1.controller.get<ForwardCmacConfig>().gamma == std::array<double, 5>{0, 0, 0, 0, 0});
  const ExperimentConfig m3 = parse_text("controller: {type: forward_cmac, gain: 2, nu: 0.02, beta: [1, 2, 3, 4, 5]}\n");
  CHECK(m3.controller.get<ForwardCmacConfig>().gamma == std::array<double, 5>{1000, 1000, 1000, 0, 0});
  CHECK(m3.controller.get<ForwardCmacConfig>().nu == std::array<double, 5>{0.02, 0.02, 0.02, 0.02, 0.02});
  CHECK(m3.controller.get<ForwardCmacConfig>().beta == std::array<double, 5>{1, 2, 3, 4, 5});
  CHECK(m3.controller.get<ForwardCmacConfig>().g1 == 2.0 * Mat2::Identity());  // G1 = G2 = gain·I unless given
  CHECK(m3.controller.get<ForwardCmacConfig>().cmac_m.inputs.size() == 10);
  CHECK(m3.controller.get<ForwardCmacConfig>().cmac_m.domain[1] == std::pair<double, double>(-M_PI, 0.0));
  const ExperimentConfig net = parse_text(
      "controller:\n  type: forward_cmac\n  g1: [[1, 0], [0, 2]]\n  cmac_f:\n    inputs: [q2, dq1]\n"
      "    domain: {dq1: [-2, 2]}\n    cells: {q2: 12}\n    layers: 8\n    table_size: 4096\n");
  CHECK(net.controller.get<ForwardCmacConfig>().g1(1, 1) == 2.0);
  CHECK(net.controller.get<ForwardCmacConfig>().g2 == 0.5 * Mat2::Identity());
  CHECK(net.controller.get<ForwardCmacConfig>().cmac_f.inputs == std::vector<std::string>{"q2", "dq1"});
  CHECK(net.controller.get<ForwardCmacConfig>().cmac_f.domain[1] == std::pair<double, double>(-2.0, 2.0));
  CHECK(net.controller.get<ForwardCmacConfig>().cmac_f.cells == std::vector<long long>{12, kDefaultCells});
  CHECK(net.controller.get<ForwardCmacConfig>().cmac_f.layers == 8);
  // The resolved config round-trips, networks and matrices included.
  const std::string yaml = to_yaml(net);
  CHECK(to_yaml(parse_experiment(YamlDocument::from_string(yaml, "r.yaml"), "r")) == yaml);
}

TEST_CASE("experiment config: bad forward_cmac keys get a precise message", "[config]") {
  const Case cases[] = {
      {"method out of range", "controller: {type: forward_cmac, method: 4}\n", "controller.method: expected a whole number in [1, 3], got '4'"},
      {"beta of wrong length", "controller: {beta: [1, 2]}\n", "controller.beta: expected a number >= 0 (for all five columns) or a list of 5 such numbers, got a list of 2"},
      {"negative gamma", "controller: {gamma: -1}\n", "controller.gamma: expected a number >= 0"},
      {"g1 not 2x2", "controller: {g1: [[1, 0]]}\n", "controller.g1: expected a number s (for s·I) or a 2×2 list of lists"},
      {"non-Hurwitz gains", "controller: {type: forward_cmac, g1: [[-1, 0], [0, 1]]}\n", "controller.g1: expected gains G1, G2 that make A"},
      {"Q not positive definite", "controller: {lyapunov_q: -1}\n", "controller.lyapunov_q: expected a symmetric positive definite 4×4 matrix"},
      {"leakage choice", "controller: {leakage: all}\n", "controller.leakage: expected one of whole, active, got 'all'"},
      {"unknown signal", "controller:\n  cmac_m: {inputs: [q1, q3]}\n", "controller.cmac_m.inputs: expected a non-empty list of distinct signal names"},
      {"repeated signal", "controller:\n  cmac_m: {inputs: [q1, q1]}\n", "'q1' is listed twice"},
      {"domain of absent signal", "controller:\n  cmac_m: {inputs: [q1], domain: {q2: [0, 1]}}\n", "controller.cmac_m.domain.q2: unknown key"},
      {"empty domain", "controller:\n  cmac_m: {domain: {q1: [1, 1]}}\n", "controller.cmac_m.domain.q1: expected [lo, hi] with lo < hi"},
      {"zero cells", "controller:\n  cmac_f: {cells: 0}\n", "controller.cmac_f.cells: expected a whole number in [1,"},
      {"typo in network", "controller:\n  cmac_f: {layer: 8}\n", "controller.cmac_f.layer: unknown key; did you mean 'layers'?"},
      {"dense lattice too big", "controller:\n  type: forward_cmac\n  cmac_m: {hashed: false}\n", "controller.cmac_m:"},
      {"leakage step too big", "sim: {dt: 0.1, control_period: 0.1}\ncontroller: {beta: 100, nu: 1}\n", "controller.nu: expected control_period·beta·nu < 1"},
      {"negative e-modification", "controller:\n  cmac_f: {e_modification: -0.1}\n", "controller.cmac_f.e_modification: expected a number"},
      {"deadzone not a number", "controller:\n  cmac_m: {deadzone: small}\n", "controller.cmac_m.deadzone: expected a number"},
      {"negative smoothing", "controller:\n  cmac_m: {smoothing: -1}\n", "controller.cmac_m.smoothing: expected a number"},
      // C_F: Tc·β = 1e-3·5, so smoothing 101 gives 0.505 > ½; C_M (β = 0.05) allows far more.
      {"smoothing step too big", "controller:\n  cmac_f: {smoothing: 101}\n", "controller.cmac_f.smoothing: expected control_period·beta·smoothing <= 0.5"},
      {"typo in robust key", "controller:\n  cmac_f: {deadzon: 1}\n", "controller.cmac_f.deadzon: unknown key; did you mean 'deadzone'?"},
  };
  check_messages(cases);
}

TEST_CASE("experiment config: robust update keys per network, resolved only when on", "[config][robust]") {
  const ExperimentConfig off = parse_text("controller: {type: forward_cmac}\n");
  CHECK(off.controller.get<ForwardCmacConfig>().cmac_f.e_modification == 0.0);
  CHECK(off.controller.get<ForwardCmacConfig>().cmac_m.deadzone == 0.0);
  CHECK(off.controller.get<ForwardCmacConfig>().cmac_m.smoothing == 0.0);
  const std::string off_yaml = to_yaml(off);
  CHECK(off_yaml.find("e_modification") == std::string::npos);  // thesis configs stay byte-identical
  CHECK(off_yaml.find("deadzone") == std::string::npos);
  CHECK(off_yaml.find("smoothing") == std::string::npos);
  const ExperimentConfig on = parse_text(
      "controller:\n  type: forward_cmac\n  cmac_m: {smoothing: 2000}\n  cmac_f: {e_modification: 0.5, deadzone: 2.0e-4, smoothing: 100}\n");
  CHECK(on.controller.get<ForwardCmacConfig>().cmac_m.smoothing == 2000.0);  // Tc·β·ν_s = 1e-3·0.05·2000 = 0.1
  CHECK(on.controller.get<ForwardCmacConfig>().cmac_m.e_modification == 0.0);
  CHECK(on.controller.get<ForwardCmacConfig>().cmac_f.e_modification == 0.5);
  CHECK(on.controller.get<ForwardCmacConfig>().cmac_f.deadzone == 2.0e-4);
  CHECK(on.controller.get<ForwardCmacConfig>().cmac_f.smoothing == 100.0);
  const std::string yaml = to_yaml(on);
  CHECK_THAT(yaml, Contains("    smoothing: 2000\n  cmac_f:"));  // C_M has only its smoothing line
  CHECK_THAT(yaml, Contains("    e_modification: 0.5\n    deadzone: 0.0002\n    smoothing: 100\n"));
  const ExperimentConfig back = parse_experiment(YamlDocument::from_string(yaml, "r.yaml"), "r");
  CHECK(to_yaml(back) == yaml);
  CHECK(back.controller.get<ForwardCmacConfig>().cmac_f.deadzone == 2.0e-4);
  // Accepted, and ignored, with computed torque (a sweep may vary controller.type).
  const ExperimentConfig ct = parse_text("controller:\n  cmac_f: {deadzone: 1}\n");
  CHECK(to_yaml(ct).find("deadzone") == std::string::npos);
}

TEST_CASE("experiment config: cmac_f_prior is read, checked and resolved only when on", "[config]") {
  CHECK(parse_text("controller: {type: forward_cmac}\n").controller.get<ForwardCmacConfig>().cmac_f_prior == CmacFPrior::none);
  CHECK(to_yaml(parse_text("controller: {type: forward_cmac}\n")).find("cmac_f_prior") == std::string::npos);
  const ExperimentConfig on = parse_text("controller: {type: forward_cmac, cmac_f_prior: model}\n");
  CHECK(on.controller.get<ForwardCmacConfig>().cmac_f_prior == CmacFPrior::model);
  const std::string yaml = to_yaml(on);
  CHECK_THAT(yaml, Contains("  cmac_f_prior: model\n"));
  CHECK(to_yaml(parse_experiment(YamlDocument::from_string(yaml, "r.yaml"), "r")) == yaml);
  const Case cases[] = {{"bad prior", "controller: {cmac_f_prior: nominal}\n",
                         "controller.cmac_f_prior: expected one of none, model, got 'nominal'"}};
  check_messages(cases);
}

TEST_CASE("experiment config: projection and cmac_f_supervision are read, mapped and resolved only when not the default", "[config]") {
  const ExperimentConfig d = parse_text("controller: {type: forward_cmac}\n");
  CHECK(d.controller.get<ForwardCmacConfig>().projection == CmacMProjection::positive_definite);
  CHECK(d.controller.get<ForwardCmacConfig>().cmac_f_supervision == CmacFSupervision::corrected);
  CHECK(to_yaml(d).find("projection") == std::string::npos);
  CHECK(to_yaml(d).find("cmac_f_supervision") == std::string::npos);
  const ExperimentConfig on = parse_text("controller: {type: forward_cmac, projection: invertible, cmac_f_supervision: printed_target}\n");
  const ForwardCmacConfig& f = on.controller.get<ForwardCmacConfig>();
  CHECK(f.projection == CmacMProjection::invertible);
  CHECK(f.cmac_f_supervision == CmacFSupervision::printed_target);
  const ForwardCmacParams p = forward_cmac_params<Arm>(f, 1e-3);
  CHECK(p.projection == CmacMProjection::invertible);
  CHECK(p.cmac_f_supervision == CmacFSupervision::printed_target);
  const std::string yaml = to_yaml(on);
  CHECK_THAT(yaml, Contains("  projection: invertible\n"));
  CHECK_THAT(yaml, Contains("  cmac_f_supervision: printed_target\n"));
  CHECK(to_yaml(parse_experiment(YamlDocument::from_string(yaml, "r.yaml"), "r")) == yaml);
  CHECK(parse_text("controller: {projection: none, cmac_f_supervision: printed_sign}\n").controller.get<ForwardCmacConfig>().cmac_f_supervision ==
        CmacFSupervision::printed_sign);
  const Case cases[] = {
      {"bad projection", "controller: {projection: definite}\n", "controller.projection: expected one of pd, invertible, none, got 'definite'"},
      {"bad sign", "controller: {cmac_f_supervision: printed}\n",
       "controller.cmac_f_supervision: expected one of corrected, printed_sign, printed_target, got 'printed'"}};
  check_messages(cases);
}

TEST_CASE("experiment config: baseline controller keys", "[config][baseline]") {
  const ExperimentConfig d = parse_text("");
  CHECK(d.controller.get<PdConfig>().kp == Vec2(100.0, 100.0));
  CHECK(d.controller.get<PdConfig>().kv == Vec2(20.0, 20.0));
  CHECK(d.controller.get<SlotineLiConfig>().lambda == 5.0);
  CHECK(d.controller.get<SlotineLiConfig>().kd == Vec2(20.0, 20.0));
  CHECK(d.controller.get<SlotineLiConfig>().adaptation == std::array<double, 5>{1000.0, 1000.0, 1000.0, 10.0, 10.0});
  CHECK(d.controller.get<AdaptiveCtConfig>().adaptation == std::array<double, 5>{1000.0, 1000.0, 1000.0, 10.0, 10.0});
  CHECK(d.controller.get<AdaptiveCtConfig>().psi == 0.25);
  CHECK(d.controller.get<SlotineLiConfig>().param_floor == 0.2);
  CHECK(d.controller.get<AdaptiveCtConfig>().param_floor == 0.2);
  // A thesis type's resolved config does not mention the baseline keys.
  for (const char* key : {"kp:", "kv:", "lambda:", "kd:", "adaptation:", "psi:", "param_floor:"}) {
    CAPTURE(key);
    CHECK(to_yaml(d).find(key) == std::string::npos);
    CHECK(to_yaml(parse_text("controller: {type: forward_cmac}\n")).find(key) == std::string::npos);
  }
  const ExperimentConfig pd = parse_text("controller: {type: pd, kp: [50, 30], kv: 7}\n");
  CHECK(pd.controller.get<PdConfig>().kp == Vec2(50.0, 30.0));
  CHECK(pd.controller.get<PdConfig>().kv == Vec2(7.0, 7.0));
  const ExperimentConfig sl = parse_text("controller: {type: slotine_li, lambda: 2, kd: 4, adaptation: [1, 2, 3, 4, 5], param_floor: 0.5}\n");
  CHECK(sl.controller.get<SlotineLiConfig>().adaptation == std::array<double, 5>{1, 2, 3, 4, 5});
  CHECK(sl.controller.get<SlotineLiConfig>().param_floor == 0.5);
  const ExperimentConfig act = parse_text("controller: {type: adaptive_ct, gain: 5, psi: 2, adaptation: 7}\n");
  CHECK(act.controller.get<AdaptiveCtConfig>().adaptation == std::array<double, 5>{7, 7, 7, 7, 7});
  // Each resolved baseline config parses back to itself and carries its own keys only.
  for (const ExperimentConfig* c : {&pd, &sl, &act}) {
    const std::string yaml = to_yaml(*c);
    CAPTURE(yaml);
    CHECK(to_yaml(parse_experiment(YamlDocument::from_string(yaml, "r.yaml"), "r")) == yaml);
  }
  CHECK(to_yaml(pd).find("kp: [50, 30]") != std::string::npos);
  CHECK(to_yaml(pd).find("lambda:") == std::string::npos);
  CHECK(to_yaml(sl).find("kd: 4") != std::string::npos);
  CHECK(to_yaml(sl).find("psi:") == std::string::npos);
  CHECK(to_yaml(act).find("psi: 2") != std::string::npos);
  CHECK(to_yaml(act).find("kp:") == std::string::npos);
}

TEST_CASE("experiment config: bad baseline keys get a precise message", "[config][baseline]") {
  const Case cases[] = {
      {"zero kp", "controller: {kp: 0}\n", "controller.kp: expected a number > 0 (both joints) or a list of 2 such numbers, got '0'"},
      {"kp of wrong length", "controller: {kp: [1, 2, 3]}\n", "controller.kp: expected a number > 0 (both joints) or a list of 2 such numbers, got a list of 3"},
      {"negative kv entry", "controller: {kv: [1, -2]}\n", "controller.kv[1]: expected a number > 0, got '-2'"},
      {"kv not a number", "controller: {kv: fast}\n", "controller.kv: expected a number > 0"},
      {"zero lambda", "controller: {lambda: 0}\n", "controller.lambda: expected a number > 0, got '0'"},
      {"negative kd", "controller: {kd: -1}\n", "controller.kd: expected a number > 0"},
      {"adaptation of wrong length", "controller: {adaptation: [1, 2, 3]}\n", "controller.adaptation: expected a number >= 0 (Γ of all five parameters p1..p5) or a list of 5 such numbers"},
      {"negative adaptation", "controller: {adaptation: -1}\n", "controller.adaptation: expected a number >= 0"},
      {"negative adaptation entry", "controller: {adaptation: [1, 1, -1, 1, 1]}\n", "bad.yaml:1:33: controller.adaptation[2]: expected a number >= 0, got '-1'"},
      {"zero psi", "controller: {psi: 0}\n", "controller.psi: expected a number > 0, got '0'"},
      {"psi not below gain", "controller: {type: adaptive_ct, gain: 0.5, psi: 0.5}\n", "controller.psi: expected psi < gain (Craig's SPR condition"},
      {"default psi above a small gain", "controller: {type: adaptive_ct, gain: 0.2}\n", "controller.gain: expected psi < gain"},
      {"param_floor one", "controller: {param_floor: 1}\n", "controller.param_floor: expected a number in (0, 1), got '1'"},
      {"param_floor zero", "controller: {param_floor: 0}\n", "controller.param_floor: expected a number in (0, 1)"},
      {"typo'd baseline key", "controller: {lamda: 2}\n", "controller.lamda: unknown key; did you mean 'lambda'?"},
  };
  check_messages(cases);
  // psi >= gain is fine for the types that do not use psi (a sweep may vary controller.type).
  CHECK(parse_text("controller: {type: slotine_li, gain: 0.1}\n").controller.get<AdaptiveCtConfig>().psi == 0.25);
}

namespace {

std::string load_error(const std::string& yaml, const std::vector<std::string>& overrides) {
  test::TempDir dir("limits");
  const std::string path = dir.file("base.yaml");
  test::write_text(path, yaml);
  try {
    load_experiment(path, overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "<no error>";
}

}  // namespace

TEST_CASE("config limits: a CMAC table larger than the CMAC accepts is refused when the config is read", "[config][limits]") {
  // 2^27 doubles of table; a row of 3 outputs is padded to 4 doubles, of 2 outputs to 2.
  CHECK(cmac_max_rows(3) == 33554432);
  CHECK(cmac_max_rows(2) == 67108864);
  CHECK(cmac_max_rows(1) == 134217728);
  CHECK_THAT(load_error("iterations: 1\n", {"controller.cmac_m.table_size=67108864"}),
             Contains("--set controller.cmac_m.table_size=67108864: controller.cmac_m.table_size: expected a whole number in [1, 33554432], got '67108864'"));
  CHECK_THAT(load_error("iterations: 1\n", {"controller.cmac_f.table_size=67108865"}),
             Contains("controller.cmac_f.table_size: expected a whole number in [1, 67108864]"));
  CHECK(parse_text("controller:\n  cmac_f: {table_size: 67108864}\n").controller.get<ForwardCmacConfig>().cmac_f.table_size == 67108864);
  // The CMAC constructor refuses one row more than the same limit.
  CmacParams p;
  p.inputs = {CmacInputDomain{0.0, 1.0, 8}};
  p.outputs = 3;
  p.table_size = cmac_max_rows(3) + 1;
  CHECK_THROWS_AS(Cmac(p), std::invalid_argument);
}

TEST_CASE("config limits: a dense lattice larger than the CMAC accepts is refused with its key, whatever the type", "[config][limits]") {
  // 64 layers × (1048575 + 1) cells = 2^26 rows: fits C_F (2 outputs), not C_M (3 outputs).
  const char* dense = "  {inputs: [q1], cells: 1048575, layers: 64, hashed: false}\n";
  CHECK_NOTHROW(parse_text(std::string("controller:\n  cmac_f:\n") + dense));
  std::string message = "<no error>";
  try {
    parse_text(std::string("controller:\n  cmac_m:\n") + dense);
  } catch (const ConfigError& e) {
    message = e.what();
  }
  CHECK_THAT(message, Contains("bad.yaml:3:3: controller.cmac_m: dense addressing (hashed: false) needs 67108864 rows") &&
                          Contains("more than the limit 33554432 for 3 outputs"));
}

TEST_CASE("config limits: a run of more plant steps or trace rows than documented is refused naming the key", "[config][limits]") {
  CHECK_THAT(load_error("sim: {dt: 1.0e-300}\n", {}),
             Contains("base.yaml:1:11: sim.dt: a lap of 12·task.section_time = 12 s in steps of sim.dt = 1e-300 s is 1.2e+301 plant steps per lap, more than the limit 20000000"));
  CHECK_THAT(load_error("iterations: 50\n", {"sim.dt=1e-7"}), Contains("--set sim.dt=1e-7: sim.dt: ") && Contains("120000000 plant steps per lap"));
  CHECK_THAT(load_error("iterations: 50\n", {"task.section_time=1e6", "task.accel=1e-13"}),
             Contains("--set task.section_time=1e6: task.section_time: ") && Contains("12000000000 plant steps per lap"));
  // 1000 laps of 1.2e6 steps (dt = 1e-5 s) is 1.2e9 > 1e9 steps.
  CHECK_THAT(load_error("iterations: 1000\nsim: {dt: 1.0e-5}\n", {}),
             Contains("base.yaml:1:13: iterations: 1000 laps × 1200000 plant steps per lap") && Contains("is 1200000000 plant steps, more than the limit 1000000000 per run"));
  // Two traced laps of 1.2e7 steps (dt = 1e-6 s), every step kept: 2.4e7 rows > 1e7.
  CHECK_THAT(load_error("iterations: 2\nsim: {dt: 1.0e-6}\noutput: {trace_stride: 1}\n", {}),
             Contains("base.yaml:3:24: output.trace_stride: 2 traced laps of 12000000 plant steps, every 1th kept, make 24000000 rows"));
  CHECK_NOTHROW(parse_text("iterations: 2\nsim: {dt: 1.0e-6}\n"));  // every 10th: 2.4e6 rows
}

TEST_CASE("config limits: a name longer than NAME_MAX is refused at validation", "[config][limits]") {
  CHECK(parse_text("name: " + std::string(255, 'n') + "\n").name.size() == 255);
  CHECK_THAT(load_error("name: " + std::string(300, 'n') + "\n", {}),
             Contains("base.yaml:1:7: name: expected at most 255 characters (NAME_MAX: it names the output directory), got 300"));
}

TEST_CASE("config blame: an untrackable square is blamed on the key that makes it so, naming its --set", "[config][limits]") {
  CHECK_THAT(load_error("iterations: 1\ntask: {center: [0.0, 1.2]}\n", {"arm.l1=1e308"}),
             Contains("--set arm.l1=1e308: arm.l1: SquareTask: ") && Contains("; the default of this key makes it trackable"));
  CHECK_THAT(load_error("iterations: 1\ntask: {center: [0.0, 1.2]}\n", {"task.accel=5"}),
             Contains("--set task.accel=5: task.accel: SquareTask: ") && Contains("; the default of this key makes it trackable"));
  CHECK_THAT(load_error("task:\n  side: 3.0\n", {}), Contains("base.yaml:2:9: task.side: SquareTask: "));
  // Nothing single-handedly to blame: the centre, as before.
  CHECK_THAT(load_error("task: {center: [0.0, 3.0]}\narm: {l1: 5}\n", {}), Contains("base.yaml:1:16: task.center: SquareTask"));
}

TEST_CASE("config blame: a plant perturbation that makes the square unreachable is blamed on the perturbation",
          "[config][limits][reliability]") {
  // Lengths scaled by up to ±90 %: some seeds shrink the arm below the default square's reach.
  int blamed = 0;
  for (int seed = 1; seed <= 40 && blamed == 0; ++seed) {
    CAPTURE(seed);
    const std::string text = fmt::format("perturbation: {{fraction: 0.9, target: plant, seed: {}}}\n", seed);
    const std::string message = load_error(text, {});
    if (message.find("SquareTask") == std::string::npos) continue;
    CHECK_THAT(message, Contains("base.yaml:1:26: perturbation.fraction: SquareTask: ") &&
                            Contains(fmt::format("from perturbation.seed = {}) make it so: the unperturbed arm tracks the square", seed)));
    ++blamed;
  }
  CHECK(blamed == 1);
}

TEST_CASE("config blame: a section_time too small for sim.dt is blamed on task.section_time", "[config][limits]") {
  // 12·1e-5 s = 1.2e-4 s, less than one step of 1e-3 s.
  CHECK_THAT(load_error("task: {section_time: 1.0e-5}\n", {}),
             Contains("base.yaml:1:22: task.section_time: expected a lap of at least one plant step"));
  CHECK_THAT(load_error("task: {section_time: 0.00026}\n", {}),
             Contains("task.section_time: expected a lap that is a whole number of plant steps"));
  // With sim.dt given too, a lap that is not whole stays blamed on sim.dt.
  CHECK_THAT(load_error("task: {section_time: 1.5}\nsim: {dt: 0.007, control_period: 0.007}\n", {}),
             Contains("sim.dt: expected a step that divides the lap time 18 s"));
}

TEST_CASE("experiment config: every stored resolved config.yaml is what the writer writes for it", "[config][roundtrip][regression]") {
  // results/**/config.yaml were written by to_yaml; reading one and writing it again must give
  // the same bytes, so the declarations still read and write every key the stored runs used.
  namespace fs = std::filesystem;
  std::size_t checked = 0;
  for (const auto& entry : fs::recursive_directory_iterator(fdcmac::test::source_path() + "/results")) {
    if (entry.path().filename() != "config.yaml") continue;
    const std::string text = test::read_text(entry.path().string());
    CAPTURE(entry.path().string());
    CHECK(to_yaml(parse_experiment(YamlDocument::from_string(text, entry.path().string()), "stored")) == text);
    ++checked;
  }
  CHECK(checked >= 300);  // 320 when written
}

TEST_CASE("config limits: a run or sweep beyond a limit exits 2 at validation and writes nothing", "[config][limits][cli]") {
  test::TempDir dir("limits-cli");
  const std::string base = dir.file("base.yaml"), sweep = dir.file("sweep.yaml");
  test::write_text(base, "iterations: 1\n");
  // The first run of the sweep is fine; the second is beyond the CMAC's rows for 3 outputs.
  test::write_text(sweep, "iterations: 1\nsweep:\n  controller.cmac_m.table_size: [65536, 67108864]\n");
  const std::string out = dir.file("out");
  struct Case {
    std::string args;
    std::string message;
  };
  const Case cases[] = {
      {"\"" + base + "\" --set controller.cmac_m.table_size=67108864", "controller.cmac_m.table_size: expected a whole number in [1, 33554432]"},
      {"\"" + sweep + "\"", "controller.cmac_m.table_size=67108864: controller.cmac_m.table_size: expected a whole number in [1, 33554432]"},
      {"\"" + base + "\" --set sim.dt=1e-300", "--set sim.dt=1e-300: sim.dt: "},
      {"\"" + base + "\" --set name=" + std::string(300, 'n'), "name: expected at most 255 characters"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.args);
    const auto r = test::run_cli("run " + c.args + " --out \"" + out + "\" -q", dir);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Contains(c.message));
    CHECK_FALSE(std::filesystem::exists(out));
  }
}

TEST_CASE("config limits: a refused rerun over a complete sweep directory leaves it as it was", "[config][limits][cli]") {
  test::TempDir dir("limits-resweep");
  const std::string sweep = dir.file("s.yaml"), out = dir.file("out");
  test::write_text(sweep, "iterations: 1\noutput: {trace_iterations: [1]}\nsweep:\n  controller.gain: [0.5, 5]\n");
  REQUIRE(test::run_cli("run \"" + sweep + "\" --out \"" + out + "\" -q", dir).status == 0);
  const std::string csv = out + "/s/sweep.csv", plan = out + "/s/sweep-plan.yaml";
  const std::string csv_before = test::read_text(csv), plan_before = test::read_text(plan);
  REQUIRE_FALSE(csv_before.empty());
  // Beyond C_F's 2^26 rows for every run: refused before any run starts.
  const auto r = test::run_cli("run \"" + sweep + "\" --out \"" + out + "\" -q --set controller.cmac_f.table_size=67108865", dir);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Contains("controller.cmac_f.table_size: expected a whole number in [1, 67108864]"));
  CHECK(test::read_text(csv) == csv_before);
  CHECK(test::read_text(plan) == plan_before);
}
