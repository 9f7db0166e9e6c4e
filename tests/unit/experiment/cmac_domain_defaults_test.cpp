// The forward CMAC's input domains on an arm from a description (experiment/
// cmac_domain_defaults.hpp): on the published Panda the defaults against the reference's range
// computed by hand (the min-jerk swing's ends and peak speed), joined with the n-joint default,
// and the position limits read from the URDF text (not through the loader),
// given keys kept, the two-link closed form unchanged, the numbers written to config.yaml, and
// the warning line of a run whose domain is too small.
#include "fdcmac/experiment/cmac_domain_defaults.hpp"

#include <cmath>
#include <regex>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/io/file_reader.hpp"
#include "fdcmac/model/types.hpp"
#include "test_paths.hpp"
#include "test_util.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using fdcmac::ExperimentConfig;
using fdcmac::ForwardCmacConfig;

namespace {

// As if the text were configs/examples/inline.yaml: descriptions resolve against configs/examples.
ExperimentConfig cdd_parse(const std::string& text) {
  return fdcmac::parse_experiment(fdcmac::YamlDocument::from_string(text, fdcmac::test::source_path() + "/configs/examples/inline.yaml"),
                                  "inline");
}

// The Panda's joints' [lower, upper] from the URDF text: each revolute <joint name="panda_jointK">'s
// <limit … lower=… upper=…>, in file order.
std::vector<std::pair<double, double>> cdd_panda_limits() {
  const std::string text = fdcmac::read_file(fdcmac::test::source_path() + "/configs/robots/franka_panda.urdf");
  const std::regex limit(R"re(<joint name="panda_joint(\d)" type="revolute">[\s\S]*?<limit[^>]*lower="([-0-9.]+)" upper="([-0-9.]+)")re");
  std::vector<std::pair<double, double>> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), limit); it != std::sregex_iterator(); ++it) {
    REQUIRE(std::stoi((*it)[1]) == static_cast<int>(out.size()) + 1);
    out.emplace_back(std::stod((*it)[2]), std::stod((*it)[3]));
  }
  return out;
}

// from/to of the Panda config below: joint 4 swings over nearly its whole range [−3.0718, −0.0698].
const std::vector<double> kFrom = {0.0, -0.4, 0.0, -3.0, 0.0, 1.6, 0.8};
const std::vector<double> kTo = {0.6, 0.2, 0.4, -0.1, 0.4, 2.0, 1.2};

std::string cdd_panda(const std::string& controller_extra) {
  return "arm: {description: ../robots/franka_panda.urdf, tip: panda_link8}\n"
         "joint_task: {from: [0.0, -0.4, 0.0, -3.0, 0.0, 1.6, 0.8], to: [0.6, 0.2, 0.4, -0.1, 0.4, 2.0, 1.2], dwell: 0.5}\n"
         "task: {section_time: 0.5}\n"
         "controller:\n  type: forward_cmac\n" + controller_extra;
}

}  // namespace

TEST_CASE("CMAC domains on the Panda: the reference's range widened, cut to the URDF's limits", "[cmac_domain_defaults]") {
  const ExperimentConfig c = cdd_parse(cdd_panda(""));
  const ForwardCmacConfig& f = c.controller.get<ForwardCmacConfig>();
  const std::vector<std::pair<double, double>> limits = cdd_panda_limits();
  REQUIRE(limits.size() == 7);
  // Seven joints: the default inputs are q1 … q7, dq1 … dq7 (5n = 35 is beyond a CMAC's inputs).
  REQUIRE(f.cmac_m.inputs.size() == 14);
  // A min-jerk swing from `from` to `to` and back in the lap of 12 · 0.5 = 6 s: each half is
  // T = 3 s, of which T_m = 3 − 0.5 = 2.5 s move. q spans [from, to]; q̇ peaks at 15/8 · Δ / T_m
  // (the quintic's s' = 30τ²(1 − τ)² at τ = ½), both signs over the lap.
  // Each widened range is joined with the n-joint default ([−π, π] rad, [−1, 1] rad/s) and an
  // angle's then cut to the joint's limits.
  for (int j = 0; j < 7; ++j) {
    CAPTURE(j + 1);
    const double lo = std::min(kFrom[j], kTo[j]), hi = std::max(kFrom[j], kTo[j]);
    const double half = 1.25 * 0.5 * (hi - lo) + 0.1;
    const double expected_lo = std::max(std::min(0.5 * (lo + hi) - half, -fdcmac::kPi), limits[j].first);
    const double expected_hi = std::min(std::max(0.5 * (lo + hi) + half, fdcmac::kPi), limits[j].second);
    CHECK(f.cmac_m.inputs[j] == "q" + std::to_string(j + 1));
    CHECK_THAT(f.cmac_m.domain[j].first, WithinAbs(expected_lo, 1e-12));
    CHECK_THAT(f.cmac_m.domain[j].second, WithinAbs(expected_hi, 1e-12));
    const double peak = 15.0 / 8.0 * (hi - lo) / 2.5;
    const double rate = std::max(1.25 * peak + 0.1, 1.0);
    CHECK(f.cmac_m.inputs[7 + j] == "dq" + std::to_string(j + 1));
    CHECK_THAT(f.cmac_m.domain[7 + j].first, WithinAbs(-rate, 1e-9));
    CHECK_THAT(f.cmac_m.domain[7 + j].second, WithinAbs(rate, 1e-9));
  }
  // Joint 4's swing, widened, would pass both of its limits: its domain is exactly [lower, upper];
  // so is joint 1's [−π, π] cut to ±2.8973. Joint 4 swings at up to 15/8 · 2.9 / 2.5 = 2.175 rad/s:
  // its rate domain ±(1.25 · 2.175 + 0.1) is wider than ±1; joint 1's (0.45 rad/s) is ±1.
  CHECK(f.cmac_m.domain[3].first == limits[3].first);
  CHECK(f.cmac_m.domain[3].second == limits[3].second);
  CHECK(f.cmac_m.domain[0] == limits[0]);
  CHECK_THAT(f.cmac_m.domain[10].second, WithinAbs(1.25 * 2.175 + 0.1, 1e-9));
  CHECK(f.cmac_m.domain[7] == std::make_pair(-1.0, 1.0));
  CHECK(f.cmac_f.domain == f.cmac_m.domain);
  // config.yaml gives every domain, so it parses back to the same numbers (kept as given).
  const std::string yaml = fdcmac::to_yaml(c);
  CHECK_THAT(yaml, Contains("q4: [-3.0718, -0.0698]"));
  // (config.yaml names the run directory's copy of the description; here the file itself)
  std::string here = yaml;
  const std::size_t copy = here.find("arm_description.urdf");
  REQUIRE(copy != std::string::npos);
  here.replace(copy, std::string("arm_description.urdf").size(), "../robots/franka_panda.urdf");
  const ExperimentConfig again = cdd_parse(here);
  CHECK(again.controller.get<ForwardCmacConfig>().cmac_m.domain == f.cmac_m.domain);
  CHECK(fdcmac::to_yaml(again) == yaml);  // the same text, config hash included
}

TEST_CASE("CMAC domains: a given domain is kept, the others default, and the two-link arm keeps SPEC §5's", "[cmac_domain_defaults]") {
  const ExperimentConfig c = cdd_parse(cdd_panda("  cmac_m: {domain: {q2: [-0.5, 0.25], dq7: [-3, 3]}}\n"));
  const ForwardCmacConfig& f = c.controller.get<ForwardCmacConfig>();
  CHECK(f.cmac_m.domain[1] == std::make_pair(-0.5, 0.25));
  CHECK(f.cmac_m.domain[13] == std::make_pair(-3.0, 3.0));
  CHECK(f.cmac_m.domain_given[1]);
  CHECK_FALSE(f.cmac_m.domain_given[0]);
  // The other inputs as without the key; C_F, not given any, all default.
  const ExperimentConfig plain_config = cdd_parse(cdd_panda(""));
  const ForwardCmacConfig& plain = plain_config.controller.get<ForwardCmacConfig>();
  for (std::size_t i = 0; i < 14; ++i) {
    if (i != 1 && i != 13) CHECK(f.cmac_m.domain[i] == plain.cmac_m.domain[i]);
  }
  CHECK(f.cmac_f.domain == plain.cmac_f.domain);
  // The closed form: SPEC §5's q1 ∈ [0, π], q2 ∈ [−π, 0], rates [−1, 1], whatever the path.
  const ExperimentConfig two_config = cdd_parse("controller: {type: forward_cmac}\n");
  const ForwardCmacConfig& two = two_config.controller.get<ForwardCmacConfig>();
  REQUIRE(two.cmac_m.inputs.size() == 10);
  CHECK(two.cmac_m.domain[0] == std::make_pair(0.0, fdcmac::kPi));
  CHECK(two.cmac_m.domain[1] == std::make_pair(-fdcmac::kPi, 0.0));
  CHECK(two.cmac_m.domain[2] == std::make_pair(-1.0, 1.0));
}

TEST_CASE("CMAC domains cover every scheduled path the run reaches, not task.path alone", "[cmac_domain_defaults]") {
  // Joint 1 follows 0.2 sin(2π t / 12) in lap 1, then 3 + sin(2π t / 12) from lap 2: over both
  // it spans [−0.2, 4]; widened about the centre 1.9 by 1.25 · 2.1 + 0.1 = 2.725 and joined with
  // the n-joint default [−π, π] (three_link_planar.urdf has no position limits): [−π, 4.625].
  // task.path alone would give [−0.35, 0.35], inside the default: [−π, π].
  const std::string f12 = "frequency: 0.08333333333333333";
  const ExperimentConfig c = cdd_parse(
      "iterations: 2\narm: {description: ../robots/three_link_planar.urdf}\n"
      "task:\n  path: joint_sinusoids\n  period: 12\n  joints: [{offset: 0, terms: [{amplitude: 0.2, " + f12 + "}]}, {}, {}]\n"
      "  path_schedule:\n    - {from_iteration: 2, path: joint_sinusoids, period: 12, joints: [{offset: 3, terms: [{amplitude: 1, " +
      f12 + "}]}, {}, {}]}\n"
      "controller: {type: forward_cmac}\n");
  const ForwardCmacConfig& f = c.controller.get<ForwardCmacConfig>();
  REQUIRE(f.cmac_m.inputs.size() >= 2);
  REQUIRE(f.cmac_m.inputs[0] == "q1");
  REQUIRE(f.cmac_m.inputs[1] == "q2");
  CHECK(f.cmac_m.domain[0].first == -fdcmac::kPi);
  CHECK_THAT(f.cmac_m.domain[0].second, WithinAbs(4.625, 1e-9));
  CHECK(f.cmac_m.domain[1] == std::make_pair(-fdcmac::kPi, fdcmac::kPi));  // joint 2 rests at 0 in both
  CHECK(f.cmac_f.domain == f.cmac_m.domain);
  // An entry the run never reaches (from lap 3 of 2) is not followed, so it does not widen a domain.
  const ExperimentConfig unreached = cdd_parse(
      "iterations: 2\narm: {description: ../robots/three_link_planar.urdf}\n"
      "task:\n  path: joint_sinusoids\n  period: 12\n  joints: [{offset: 0, terms: [{amplitude: 0.2, " + f12 + "}]}, {}, {}]\n"
      "  path_schedule:\n    - {from_iteration: 3, path: joint_sinusoids, period: 12, joints: [{offset: 3, terms: [{amplitude: 1, " +
      f12 + "}]}, {}, {}]}\n"
      "controller: {type: forward_cmac}\n");
  CHECK(unreached.controller.get<ForwardCmacConfig>().cmac_m.domain[0] == std::make_pair(-fdcmac::kPi, fdcmac::kPi));
}
