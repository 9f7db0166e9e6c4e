// Tests for the n-joint experiment config (experiment/description_config, experiment_n):
// arm.description, model.description and joint_task are read strictly (file:line:column, key,
// what was expected), written into the resolved config only when given (round trip), and an
// experiment with a description runs the n-joint pipeline end to end on the shipped robots.
#include "fdcmac/experiment/description_config.hpp"

#include <string>

#include <catch2/catch.hpp>

#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/io/config_error.hpp"
#include "fdcmac/io/yaml_reader.hpp"

using Catch::Matchers::Contains;
using fdcmac::ConfigError;
using fdcmac::ExperimentConfig;

namespace {

// As if the text were configs/examples/inline.yaml: descriptions resolve against configs/examples.
const std::string kSource = std::string(FDCMAC_SOURCE_DIR) + "/configs/examples/inline.yaml";

ExperimentConfig parse(const std::string& text) {
  return fdcmac::parse_experiment(fdcmac::YamlDocument::from_string(text, kSource), "inline");
}

const std::string kThreeLink =
    "arm: {description: ../robots/three_link_planar.urdf}\n"
    "joint_task: {from: [0.3, -0.8, 0.5], to: [1.2, -1.6, 1.1], dwell: 1.0}\n"
    "controller: {type: computed_torque, gain: 5}\n";

}  // namespace

TEST_CASE("arm.description and joint_task are read, resolved and written back", "[description_config]") {
  const ExperimentConfig c = parse(kThreeLink);
  REQUIRE(c.description.given());
  CHECK(c.description.joints == 3);
  CHECK(c.description.arm == std::string(FDCMAC_SOURCE_DIR) + "/configs/robots/three_link_planar.urdf");
  CHECK(c.description.from == std::vector<double>{0.3, -0.8, 0.5});
  CHECK(c.description.dwell == 1.0);
  const std::string yaml = fdcmac::to_yaml(c);
  CHECK_THAT(yaml, Contains("  description: \"" + c.description.arm + "\"\n"));
  CHECK_THAT(yaml, Contains("joint_task:\n  from: [0.3, -0.8, 0.5]\n  to: [1.2, -1.6, 1.1]\n  dwell: 1\n"));
  // The resolved config parses back to the same resolved config (from anywhere: the path is absolute).
  const ExperimentConfig again = fdcmac::parse_experiment(fdcmac::YamlDocument::from_string(yaml, "/tmp/elsewhere/config.yaml"), "x");
  CHECK(fdcmac::to_yaml(again) == yaml);
  // Without a description nothing of it is written.
  const std::string plain = fdcmac::to_yaml(parse("controller: {type: computed_torque}\n"));
  CHECK(plain.find("description") == std::string::npos);
  CHECK(plain.find("joint_task") == std::string::npos);
}

TEST_CASE("bad n-joint configs are refused with the place, the key and what was expected", "[description_config]") {
  const auto refuses = [](const std::string& text, const std::string& what) {
    CAPTURE(text);
    CHECK_THROWS_MATCHES(parse(text), ConfigError,
                         Catch::Matchers::Predicate<ConfigError>(
                             [&](const ConfigError& e) {
                               const std::string m = e.what();
                               return m.find(kSource + ":") == 0 && m.find(what) != std::string::npos;
                             },
                             what));
  };
  refuses("arm: {description: ../robots/none.urdf}\njoint_task: {from: [0], to: [1]}\n",
          "arm.description: " + std::string(FDCMAC_SOURCE_DIR) + "/configs/robots/none.urdf: cannot open robot description");
  refuses("arm: {description: ../robots/three_link_planar.urdf}\njoint_task: {from: [0.3, -0.8], to: [1.2, -1.6, 1.1]}\n",
          "joint_task.from: expected a list of 3 numbers");
  refuses("arm: {description: ../robots/three_link_planar.urdf}\njoint_task: {to: [1.2, -1.6, 1.1]}\n",
          "expected joint_task.from: 3 joint angles");
  refuses(kThreeLink + "sim: {dt: 0.001}\n" + "model: {description: ../robots/ur5.urdf}\n",
          "model.description: expected a model of the arm's 3 joints");
  refuses("joint_task: {from: [0.3], to: [1.2]}\n", "joint_task: expected arm.description too");
  refuses("arm: {description: ../robots/three_link_planar.urdf}\njoint_task: {from: [0, 0, 0], to: [1, 1, 1]}\n"
          "controller: {type: pd}\n",
          "controller.type: expected a controller with an n-joint law for arm.description (computed_torque, forward_cmac), got 'pd'");
  refuses("arm: {description: ../robots/three_link_planar.urdf}\njoint_task: {from: [0, 0, 0], to: [1, 1, 1], dwell: 6}\n"
          "controller: {type: computed_torque}\n",
          "joint_task.dwell: expected less than half the lap");
}

TEST_CASE("an experiment with arm.description runs the n-joint pipeline", "[description_config]") {
  ExperimentConfig c = parse(kThreeLink + "iterations: 2\nsim: {dt: 0.001}\noutput: {trace_iterations: [2], trace_stride: 100}\n");
  const fdcmac::ExperimentResult r = fdcmac::run_experiment(c);
  REQUIRE_FALSE(r.simulation.status.diverged);
  CHECK(r.simulation.iterations.rows() == 2);
  CHECK(r.simulation.plant_steps == 24000);
  CHECK(r.simulation.trace.rows() == 120);
  const auto& cols = r.simulation.iterations.columns;
  CHECK(std::find(cols.begin(), cols.end(), "rms_q_err_3_rad") != cols.end());
  // Exact model, gain 5 on a slow swing: joint errors of micro-radians.
  const std::size_t c3 = static_cast<std::size_t>(std::find(cols.begin(), cols.end(), "rms_q_err_3_rad") - cols.begin());
  CHECK(r.simulation.iterations.at(1, c3) < 1e-4);
}
