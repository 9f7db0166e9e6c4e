// Tests of `task.placement` and the choice of reference for an arm from a description
// (task/path_placement_config, experiment/experiment_config, experiment/cartesian_reference): task.path
// selects the Cartesian reference, its keys are read strictly and written back (round trip), bad
// placements and untrackable paths are refused at load with the place, the key and the first bad
// sample, and computed torque with the real model tracks the example squares to micrometres.
#include "fdcmac/task/path_placement_config.hpp"

#include <filesystem>
#include <string>

#include <catch2/catch.hpp>

#include "test_util.hpp"

#include "fdcmac/experiment/description_config.hpp"
#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/io/config_error.hpp"
#include "fdcmac/io/yaml_reader.hpp"
#include "test_paths.hpp"

using Catch::Matchers::Contains;
using fdcmac::ConfigError;
using fdcmac::ExperimentConfig;

namespace {

const std::string kPlacementSource = fdcmac::test::source_path() + "/configs/examples/inline.yaml";

ExperimentConfig placement_parse(const std::string& text) {
  return fdcmac::parse_experiment(fdcmac::YamlDocument::from_string(text, kPlacementSource), "inline");
}

const std::string kThreeLinkSquare =
    "arm: {description: ../robots/three_link_planar.urdf}\n"
    "task: {path: square, center: [0.55, 0.45], placement: {tool_orientation: [0, 0, 0.6]}}\n"
    "controller: {type: computed_torque, gain: 5}\n";

const std::string kUr5 = "arm: {description: ../robots/ur5.urdf}\ncontroller: {type: computed_torque, gain: 5}\n";

// The column `name` of lap `row` (0-based) of a per-lap table.
double placement_column(const fdcmac::Table& t, std::size_t row, const std::string& name) {
  const auto it = std::find(t.columns.begin(), t.columns.end(), name);
  REQUIRE(it != t.columns.end());
  return t.at(row, static_cast<std::size_t>(it - t.columns.begin()));
}

}  // namespace

TEST_CASE("task.path with arm.description selects the placed Cartesian reference", "[path_placement_config]") {
  const ExperimentConfig c = placement_parse(kThreeLinkSquare);
  CHECK(c.described_arm().cartesian.given);
  CHECK(c.described_arm().cartesian.joints == 3);
  CHECK(c.described_arm().cartesian.placement.tool_orientation == Eigen::Vector3d(0, 0, 0.6));
  CHECK_FALSE(c.described_arm().cartesian.placement.elbow_positive);
  const std::string yaml = fdcmac::to_yaml(c);
  CHECK_THAT(yaml, Contains("task:\n  path: square\n  center: [0.55, 0.45]\n"));
  CHECK_THAT(yaml, Contains("  placement:\n    origin: [0, 0, 0]\n    rotation: [0, 0, 0]\n    tool_orientation: [0, 0, 0.6]\n"
                            "    elbow: negative\n    ik_tolerance: 1e-10\n    min_singular_value: 0.01\n"));
  CHECK(yaml.find("joint_task") == std::string::npos);
  CHECK(yaml.find("start:") == std::string::npos);
  // The resolved config parses back to itself in a run directory (beside its copy of the
  // description, which the resolved config names: write_referenced_files).
  const fdcmac::test::TempDir run("placement-roundtrip");
  const std::string dir = run.path().string();
  fdcmac::write_referenced_files(c, dir);
  const ExperimentConfig again = fdcmac::parse_experiment(fdcmac::YamlDocument::from_string(yaml, dir + "/config.yaml"), "x");
  CHECK(fdcmac::to_yaml(again) == yaml);

  // Six joints: start (required) and the tool orientation, no elbow; a circle as well.
  const ExperimentConfig u = placement_parse(
      kUr5 + "task: {path: circle, center: [0, 0], radius: 0.08, period: 12, placement: {origin: [-0.49, -0.11, 0.35], "
             "tool_orientation: [3.141592653589793, 0, 1.5707963267948966], start: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]}}\n");
  CHECK(u.described_arm().cartesian.placement.start.size() == 6);
  const std::string uy = fdcmac::to_yaml(u);
  CHECK_THAT(uy, Contains("    start: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]\n"));
  CHECK(uy.find("elbow") == std::string::npos);
  const fdcmac::test::TempDir run6("placement-roundtrip-ur5");
  fdcmac::write_referenced_files(u, run6.path().string());
  CHECK(fdcmac::to_yaml(fdcmac::parse_experiment(
            fdcmac::YamlDocument::from_string(uy, run6.path().string() + "/config.yaml"), "x")) == uy);

  // Without task.path the n-joint arm keeps joint_task; a two-link config writes nothing new.
  const ExperimentConfig j = placement_parse("arm: {description: ../robots/three_link_planar.urdf}\n"
                                             "joint_task: {from: [0.3, -0.8, 0.5], to: [1.2, -1.6, 1.1]}\n");
  CHECK_FALSE(j.described_arm().cartesian.given);
  CHECK(fdcmac::to_yaml(j).find("placement") == std::string::npos);
  const std::string plain = fdcmac::to_yaml(placement_parse("controller: {type: computed_torque}\n"));
  CHECK(plain.find("placement") == std::string::npos);
  CHECK(plain.find("path:") == std::string::npos);
}

TEST_CASE("bad placements and untrackable paths are refused at load with the key and the first bad sample",
          "[path_placement_config]") {
  const auto refuses = [](const std::string& text, const std::string& what) {
    CAPTURE(text);
    CHECK_THROWS_MATCHES(placement_parse(text), ConfigError,
                         Catch::Matchers::Predicate<ConfigError>(
                             [&](const ConfigError& e) {
                               const std::string m = e.what();
                               return m.find(kPlacementSource + ":") == 0 && m.find(what) != std::string::npos;
                             },
                             what));
  };
  refuses("task: {placement: {origin: [0, 0, 0]}}\n", "task.placement: expected arm.description too");
  refuses("arm: {description: ../robots/three_link_planar.urdf}\njoint_task: {from: [0, 0, 0], to: [1, 1, 1]}\n"
          "task: {placement: {origin: [0, 0, 0]}}\n",
          "task.placement: expected task.path too");
  refuses(kThreeLinkSquare + "joint_task: {from: [0, 0, 0], to: [1, 1, 1]}\n", "joint_task: expected no joint_task with task.path");
  refuses("arm: {description: ../robots/two_link.urdf}\ntask: {path: square, placement: {tool_orientation: [0, 0, 1]}}\n",
          "task.placement.tool_orientation: expected no tool_orientation on a two-joint arm");
  refuses(kUr5 + "task: {path: square, center: [0, 0], placement: {origin: [0.45, 0.1, 0.3]}}\n",
          "task.placement.start: expected the IK's start guess");
  refuses(kUr5 + "task: {path: square, placement: {elbow: positive, start: [0, 0, 0, 0, 0, 0]}}\n",
          "task.placement.elbow: expected no elbow on a 6-joint arm");
  refuses("arm: {description: ../robots/three_link_planar.urdf}\ntask: {path: square, placement: {start: [0, 0, 0]}}\n",
          "task.placement.start: expected no start on a 3-joint arm");
  refuses("arm: {description: ../robots/three_link_planar.urdf}\ntask: {path: square, placement: {ik_tolerance: 0}}\n",
          "task.placement.ik_tolerance: expected a tolerance > 0");
  refuses("arm: {description: ../robots/three_link_planar.urdf}\ntask: {path: square, center: [0.55, 0.45], "
          "placement: {tool_orientation: [0.2, 0, 0]}}\n",
          "task.placement: a planar arm holds its tool turned about z only");
  // The square at the thesis's centre (0, 1.2) is beyond the three-link arm's 1.2 m reach.
  refuses("arm: {description: ../robots/three_link_planar.urdf}\ntask: {path: square}\n",
          "task.path: the square path is not trackable by " + fdcmac::test::source_path() +
              "/configs/robots/three_link_planar.urdf: at t = 0 s, p = (");
  refuses("arm: {description: ../robots/three_link_planar.urdf}\ntask: {path: circle, center: [0, 0], radius: 0.5}\n",
          "the lap does not close: joint 1");
  refuses(kUr5 + "task: {path: square, center: [-1.5, 0], placement: {origin: [-0.49, -0.11, 0.35], "
                 "tool_orientation: [3.141592653589793, 0, 1.5707963267948966], start: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]}}\n",
          "the IK did not converge");
  refuses("arm: {description: ../robots/three_link_planar.urdf}\n"
          "task: {path: joint_sinusoids, joints: [{offset: 0}, {offset: 0}]}\n",
          "2:39: task.joints: expected 3 entries (one per joint of the 3-joint arm), got 2");
  refuses("arm: {description: ../robots/three_link_planar.urdf}\njoint_task: {from: [0, 0, 0], to: [1, 1, 1]}\n"
          "task: {path_schedule: [{from_iteration: 2, path: square}]}\n",
          "3:23: task.path_schedule: expected task.path too");
}

TEST_CASE("Computed torque with the real model tracks the example squares to micrometres", "[path_placement_config][sim][slow]") {
  for (const char* name : {"three_link_square", "ur5_square"}) {
    CAPTURE(name);
    const ExperimentConfig c =
        fdcmac::load_experiment(fdcmac::test::source_path() + "/configs/examples/" + name + ".yaml", {"iterations=2"});
    REQUIRE(c.described_arm().cartesian.given);
    const fdcmac::ExperimentResult r = fdcmac::run_experiment(c);
    REQUIRE_FALSE(r.simulation.status.diverged);
    REQUIRE(r.simulation.iterations.rows() == 2);
    for (std::size_t lap = 0; lap < 2; ++lap) {
      const double worst = placement_column(r.simulation.iterations, lap, "max_pos_err_m");
      CAPTURE(lap, worst);
      CHECK(worst < 1e-5);  // measured 0.44 µm (three-link), 5.1 µm (UR5, gravity, gain 200)
    }
  }
}

namespace {

// A four-joint spatial arm (the first four joints of tests/data/panda_like_7dof.urdf): no IK here.
const char* const kFourJoints = R"(<?xml version="1.0"?>
<robot name="four">
  <link name="base"/>
  <joint name="j1" type="continuous"><parent link="base"/><child link="l1"/><origin xyz="0 0 0.333"/><axis xyz="0 0 1"/></joint>
  <link name="l1"><inertial><mass value="3"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j2" type="continuous"><parent link="l1"/><child link="l2"/><origin rpy="-1.5707963267948966 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l2"><inertial><mass value="3"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j3" type="continuous"><parent link="l2"/><child link="l3"/><origin xyz="0 -0.316 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l3"><inertial><mass value="2"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial></link>
  <joint name="j4" type="continuous"><parent link="l3"/><child link="l4"/><origin xyz="0.0825 0 0" rpy="1.5707963267948966 0 0"/><axis xyz="0 0 1"/></joint>
  <link name="l4"><inertial><origin xyz="0 0.2 0"/><mass value="2"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.01"/></inertial></link>
</robot>
)";

const std::string kSeven = "arm: {description: ../../tests/data/panda_like_7dof.urdf}\ncontroller: {type: computed_torque, gain: 5}\n";
const std::string kSevenCircle =
    "task:\n  path: circle\n  center: [0, 0]\n  radius: 0.1\n  period: 6\n  placement:\n"
    "    origin: [0.3, 0, 0.5]\n    rotation: [1.5707963267948966, 0, 0]\n"
    "    tool_orientation: [3.141592653589793, 0, -0.7853981633974483]\n"
    "    start: [0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966, 0.7853981633974483]\n";

}  // namespace

TEST_CASE("redundant arms: a 7-joint Cartesian path loads, and the messages say what each IK takes", "[path_placement_config]") {
  const ExperimentConfig c = placement_parse(kSeven + kSevenCircle);
  REQUIRE(c.described_arm().cartesian.given);
  CHECK(c.described_arm().cartesian.placement.posture == c.described_arm().cartesian.placement.start);  // posture defaults to start
  const std::string yaml = fdcmac::to_yaml(c);
  CHECK_THAT(yaml, Contains("    posture: [0, -0.7853981633974483, 0, -2.356194490192345, 0, 1.5707963267948966, 0.7853981633974483]\n"));
  const auto error_of = [](const std::string& text) { return fdcmac::test::config_error_of([&] { placement_parse(text); }); };
  CHECK_THAT(error_of(kSeven + kSevenCircle + "    elbow: positive\n"),
             Contains("task.placement.elbow: expected no elbow on a 7-joint arm: the analytic IK of planar arms of 2 or 3 "
                      "joints takes `elbow`, the numerical IK of arms of 6 joints or more takes `start`, and beyond 6 joints "
                      "`posture`"));
  CHECK_THAT(error_of(kSeven + kSevenCircle + "    posture: [0, 0, 0]\n"),
             Contains("inline.yaml:13:14: task.placement.posture: expected a list of 7 numbers"));
  CHECK_THAT(error_of(kUr5 + "task: {path: square, placement: {posture: [0, 0, 0, 0, 0, 0], start: [0, 0, 0, 0, 0, 0]}}\n"),
             Contains("task.placement.posture: expected no posture on a 6-joint arm: it has no self-motion"));
  // An arm with no IK: the message lists what is supported, and names no internal class.
  const fdcmac::test::TempDir tmp("four-joints");
  fdcmac::test::write_text(tmp.file("four.urdf"), kFourJoints);
  const std::string four = fdcmac::test::config_error_of([&] {
    fdcmac::parse_experiment(fdcmac::YamlDocument::from_string("arm: {description: four.urdf}\ncontroller: {type: computed_torque}\n"
                                                               "task: {path: square, center: [0, 0], placement: {origin: [0.4, 0, 0.4]}}\n",
                                                               tmp.file("four.yaml")),
                             "four");
  });
  CHECK_THAT(four, Contains("four.yaml:3:") && Contains("task.placement: no IK for ") && Contains("(4 joints, ") &&
                       Contains("Cartesian paths are supported on planar arms of 2 or 3 revolute joints about the base's z "
                                "(analytic IK) and on arms of 6 joints or more") &&
                       Contains("give this arm a joint_task instead"));
  CHECK_THAT(four, !Contains("CartesianJointReference"));
}

TEST_CASE("reliability: a placed path refused for a --set or sweep value names that value, not a line of the file",
          "[path_placement_config][reliability][cli]") {
  // The three-link square of the example (analytic IK: each load is milliseconds) tracks as
  // written; each value below breaks it. Its error is located on the --set (or the sweep value)
  // that changed the task, exit 2, and nothing is written.
  namespace fs = std::filesystem;
  const fdcmac::test::TempDir dir("placement-set-blame");
  const std::string config = dir.file("square.yaml"), out = dir.file("out");
  fdcmac::test::write_text(config, "iterations: 1\narm: {description: " + fdcmac::test::source_path() +
                                       "/configs/robots/three_link_planar.urdf}\n"
                                       "task: {path: square, center: [0.55, 0.45], placement: {tool_orientation: [0, 0, 0.6]}}\n"
                                       "controller: {type: computed_torque, gain: 5}\n");
  const auto refused = [&](const std::string& args, const std::string& where) {
    CAPTURE(args);
    const fdcmac::test::CommandResult r = fdcmac::test::run_cli("run \"" + config + "\" " + args + " --out \"" + out + "\"", dir);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Contains("fdcmac: error: " + where));
    CHECK(r.output.find("square.yaml:3:") == std::string::npos);  // not the file's task line
    CHECK_FALSE(fs::exists(out));
  };
  // Unreachable after the placement moves (domain error of the IK): blamed on the --set.
  refused("--set 'task.placement.origin=[2, 0, 0]'",
          "--set task.placement.origin=[2, 0, 0]: task.placement.origin: the square path is not trackable by ");
  refused("--set 'task.placement={origin: [2, 0, 0]}'", "--set task.placement={origin: [2, 0, 0]}: task.placement: the square");
  refused("--set task.placement.min_singular_value=1",
          "--set task.placement.min_singular_value=1: task.placement.min_singular_value: the square path is not trackable");
  // A placement the IK cannot take (invalid argument), and a moved centre.
  refused("--set 'task.placement.tool_orientation=[0.2, 0, 0]'",
          "--set task.placement.tool_orientation=[0.2, 0, 0]: task.placement.tool_orientation: a planar arm holds its tool "
          "turned about z only");
  refused("--set 'task.center=[3, 0]'", "--set task.center=[3, 0]: task.center: the square path is not trackable");
  // Several: the latest value that changed the task; a value outside the task is not blamed.
  refused("--set task.placement.min_singular_value=1 --set 'task.placement.origin=[2, 0, 0]' --set controller.gain=6",
          "--set task.placement.origin=[2, 0, 0]: task.placement.origin: ");
  // A sweep value: its place in the sweep file.
  const std::string sweep = dir.file("sweep.yaml");
  fdcmac::test::write_text(sweep, fdcmac::test::read_text(config) + "sweep:\n  task.placement.origin: [[0, 0, 0], [2, 0, 0]]\n");
  const fdcmac::test::CommandResult s = fdcmac::test::run_cli("run \"" + sweep + "\" --out \"" + out + "\"", dir);
  CHECK(s.status == 2);
  CHECK_THAT(s.output, Contains("sweep " + sweep + ":6:") && Contains("task.placement.origin: the square path is not trackable"));
  CHECK_FALSE(fs::exists(out));
  // A file whose own task is untrackable stays blamed on task.path at its line, whatever is given
  // outside the task on the command line.
  const std::string far = dir.file("far.yaml");
  fdcmac::test::write_text(far, fdcmac::test::read_text(config).replace(fdcmac::test::read_text(config).find("[0.55, 0.45]"), 12, "[3, 0]"));
  const fdcmac::test::CommandResult f = fdcmac::test::run_cli("run \"" + far + "\" --set controller.gain=6 --out \"" + out + "\"", dir);
  CHECK(f.status == 2);
  CHECK_THAT(f.output, Contains(far + ":3:14: task.path: the square path is not trackable"));
  CHECK_FALSE(fs::exists(out));
}
