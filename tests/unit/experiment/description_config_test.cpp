// Tests for the n-joint experiment config (experiment/description_config, experiment/cartesian_reference):
// arm.description, model.description and joint_task are read strictly (file:line:column, key,
// what was expected), written into the resolved config only when given (round trip), and an
// experiment with a description runs the n-joint pipeline end to end on the shipped robots.
#include "fdcmac/experiment/description_config.hpp"

#include <cmath>
#include <filesystem>
#include <string>
#include <variant>
#include <vector>

#include <catch2/catch.hpp>
#include <sys/stat.h>
#include <fmt/format.h>

#include "test_util.hpp"

#include "fdcmac/control/adaptive_ct_config.hpp"
#include "fdcmac/control/pd_config.hpp"
#include "fdcmac/control/slotine_li_config.hpp"
#include "fdcmac/experiment/cartesian_reference.hpp"
#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/io/config_error.hpp"
#include "fdcmac/io/file_reader.hpp"
#include "fdcmac/io/yaml_reader.hpp"
#include "fdcmac/model/types.hpp"
#include "fdcmac/task/path_config.hpp"
#include "test_paths.hpp"

using Catch::Matchers::Contains;
using fdcmac::ConfigError;
using fdcmac::ExperimentConfig;

namespace {

// As if the text were configs/examples/inline.yaml: descriptions resolve against configs/examples.
const std::string kSource = fdcmac::test::source_path() + "/configs/examples/inline.yaml";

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
  REQUIRE(c.described_arm().description.given());
  CHECK(c.described_arm().description.joints == 3);
  CHECK(c.described_arm().description.arm == fdcmac::test::source_path() + "/configs/robots/three_link_planar.urdf");
  CHECK(c.described_arm().description.from == std::vector<double>{0.3, -0.8, 0.5});
  CHECK(c.described_arm().description.dwell == 1.0);
  const std::string yaml = fdcmac::to_yaml(c);
  // The resolved config names the run directory's copy of the description (write_referenced_files).
  CHECK_THAT(yaml, Contains("  description: \"arm_description.urdf\"\n"));
  CHECK_THAT(yaml, Contains("joint_task:\n  from: [0.3, -0.8, 0.5]\n  to: [1.2, -1.6, 1.1]\n  dwell: 1\n"));
  // It parses back to the same resolved config beside that copy.
  const fdcmac::test::TempDir tmp("description-roundtrip");
  const std::string dir = tmp.path().string();
  fdcmac::write_referenced_files(c, dir);
  const ExperimentConfig again = fdcmac::parse_experiment(fdcmac::YamlDocument::from_string(yaml, dir + "/config.yaml"), "x");
  CHECK(again.described_arm().description.arm == dir + "/arm_description.urdf");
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
          "arm.description: " + fdcmac::test::source_path() + "/configs/robots/none.urdf: cannot open robot description");
  refuses("arm: {description: ../robots/three_link_planar.urdf}\njoint_task: {from: [0.3, -0.8], to: [1.2, -1.6, 1.1]}\n",
          "joint_task.from: expected a list of 3 numbers");
  refuses("arm: {description: ../robots/three_link_planar.urdf}\njoint_task: {to: [1.2, -1.6, 1.1]}\n",
          "expected joint_task.from: 3 joint angles");
  refuses(kThreeLink + "sim: {dt: 0.001}\n" + "model: {description: ../robots/ur5.urdf}\n",
          "model.description: expected a model of the arm's 3 joints");
  refuses("joint_task: {from: [0.3], to: [1.2]}\n", "joint_task: expected arm.description too");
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

TEST_CASE("joint_task.sinusoids is refused at its key: the joint sinusoids are task.path: joint_sinusoids", "[description_config]") {
  // One sinusoid reader (task/path_config.cpp): joint_task is the min-jerk swing only.
  CHECK_THAT(fdcmac::test::config_error_of([] {
               parse("arm: {description: ../robots/three_link_planar.urdf}\ncontroller: {type: computed_torque}\n"
                     "joint_task:\n  sinusoids: [{amplitudes: [0.1], cycles: [1]}, {amplitudes: [0.1], cycles: [1]}, "
                     "{amplitudes: [0.1], cycles: [1]}]\n");
             }),
             Contains(kSource + ":4:14:") && Contains("joint_task.sinusoids: expected task.path: joint_sinusoids"));
  // fdcmac run: exit 2, the place, nothing written.
  fdcmac::test::TempDir dir("fdcmac-joint-task-sines");
  fdcmac::test::write_text(dir.file("s.yaml"), "arm: {description: " + fdcmac::test::source_path() +
                                                   "/configs/robots/three_link_planar.urdf}\njoint_task:\n  from: [0, 0, 0]\n"
                                                   "  sinusoids: []\n");
  const std::string out = dir.file("out");
  const auto r = fdcmac::test::run_cli("run \"" + dir.file("s.yaml") + "\" --out \"" + out + "\"", dir);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Contains(dir.file("s.yaml") + ":4:14: joint_task.sinusoids: expected task.path: joint_sinusoids"));
  CHECK_FALSE(std::filesystem::exists(out));
}

TEST_CASE("pd and slotine_li on an n-joint arm: per-joint gains, their errors and the n-joint keys", "[description_config]") {
  const std::string arm = "arm: {description: ../robots/three_link_planar.urdf}\n"
                          "joint_task: {from: [0.3, -0.8, 0.5], to: [1.2, -1.6, 1.1]}\n";
  const ExperimentConfig pd = parse(arm + "controller: {type: pd, kp: [300, 200, 100], kv: 30}\n");
  CHECK(pd.controller.get<fdcmac::PdConfig>().kp_joints == Eigen::Vector3d(300, 200, 100));
  CHECK(pd.controller.get<fdcmac::PdConfig>().kv_joints == Eigen::Vector3d(30, 30, 30));
  const std::string pd_yaml = fdcmac::to_yaml(pd);
  CHECK_THAT(pd_yaml, Contains("  kp: [300, 200, 100]\n  kv: 30\n"));
  const ExperimentConfig sl = parse(arm + "controller: {type: slotine_li, kd: [5, 6, 7], lambda: 4, link_adaptation: [1, 2, 3]}\n");
  const auto& slc = sl.controller.get<fdcmac::SlotineLiConfig>();
  CHECK(slc.kd_joints == Eigen::Vector3d(5, 6, 7));
  CHECK(slc.link_adaptation == Eigen::Vector3d(1, 2, 3));
  CHECK_THAT(fdcmac::to_yaml(sl), Contains("  kd: [5, 6, 7]\n") && Contains("  link_adaptation: [1, 2, 3]\n"));
  // Defaults on n joints: the two-link defaults per joint; link_adaptation written on n joints.
  const ExperimentConfig sl0 = parse(arm + "controller: {type: slotine_li}\n");
  CHECK(sl0.controller.get<fdcmac::SlotineLiConfig>().kd_joints == Eigen::Vector3d(20, 20, 20));
  CHECK_THAT(fdcmac::to_yaml(sl0), Contains("  kd: 20\n") && Contains("  link_adaptation: [10, 10, 10]\n"));

  const auto refuses = [&](const std::string& ctl, const std::string& what) {
    CAPTURE(ctl);
    try {
      parse(arm + ctl);
      FAIL("accepted");
    } catch (const ConfigError& e) {
      CHECK_THAT(std::string(e.what()), Contains(kSource + ":") && Contains(what));
    }
  };
  refuses("controller: {type: pd, kp: [1, 2]}\n", "controller.kp: expected a number > 0 (every joint) or a list of 3 such numbers");
  refuses("controller: {type: pd, kv: [1, 2, 3, 4]}\n", "controller.kv: expected a number > 0 (every joint) or a list of 3");
  refuses("controller: {type: slotine_li, kd: [1, 2]}\n", "controller.kd: expected");
  refuses("controller: {type: slotine_li, adaptation: 5}\n", "controller.adaptation: expected no `adaptation` with arm.description");
  refuses("controller: {type: slotine_li, param_floor: 0.5}\n", "controller.param_floor: expected no `param_floor`");
  refuses("controller: {type: slotine_li, link_adaptation: [1, 2]}\n", "controller.link_adaptation: expected");
  refuses("controller: {type: slotine_li, link_adaptation: -1}\n", "controller.link_adaptation: expected");
  // adaptive_ct shares the n-joint law's keys and refusals with slotine_li.
  const ExperimentConfig act = parse(arm + "controller: {type: adaptive_ct, gain: 4, psi: 1, link_adaptation: [1, 0.5, 0.01]}\n");
  CHECK(act.controller.get<fdcmac::AdaptiveCtConfig>().link_adaptation == Eigen::Vector3d(1, 0.5, 0.01));
  CHECK_THAT(fdcmac::to_yaml(act), Contains("  link_adaptation: [1, 0.5, 0.01]\n"));
  CHECK(fdcmac::to_yaml(act).find("param_floor") == std::string::npos);
  refuses("controller: {type: adaptive_ct, gain: 4, psi: 1, adaptation: 5}\n",
          "inline.yaml:3:62: controller.adaptation: expected no `adaptation` with arm.description");
  refuses("controller: {type: adaptive_ct, param_floor: 0.5}\n", "inline.yaml:3:46: controller.param_floor: expected no `param_floor`");
  refuses("controller: {type: adaptive_ct, link_adaptation: [1, 2]}\n", "controller.link_adaptation: expected");
}

TEST_CASE("the two-link resolved config of pd and slotine_li is unchanged", "[description_config]") {
  const std::string pd = fdcmac::to_yaml(parse("controller: {type: pd, kp: [50, 30], kv: 7}\n"));
  CHECK_THAT(pd, Contains("  kp: [50, 30]\n  kv: 7\n"));
  const std::string sl = fdcmac::to_yaml(parse("controller: {type: slotine_li}\n"));
  CHECK_THAT(sl, Contains("  kd: 20\n"));
  CHECK(sl.find("link_adaptation") == std::string::npos);
  // And the two-joint message is still the pair's.
  try {
    parse("controller: {type: pd, kp: [1, 2, 3]}\n");
    FAIL("accepted");
  } catch (const ConfigError& e) {
    CHECK_THAT(std::string(e.what()), Contains("controller.kp: expected a number > 0 (both joints) or a list of 2 such numbers"));
  }
}

TEST_CASE("a run directory's config.yaml re-runs to the same results, also after the directory moved", "[description_config][sim]") {
  const fdcmac::test::TempDir tmp("description-rerun");
  ExperimentConfig c = parse(kThreeLink + "iterations: 1\nsim: {dt: 0.002}\noutput: {trace_iterations: [1], trace_stride: 100}\n"
                             "model: {description: ../robots/three_link_planar.urdf}\n");
  const std::string first = tmp.file("first");
  fdcmac::write_run(first, c, fdcmac::run_experiment(c));
  const std::string moved = tmp.file("moved");
  std::filesystem::rename(first, moved);
  CHECK(std::filesystem::exists(moved + "/arm_description.urdf"));
  CHECK(std::filesystem::exists(moved + "/model_description.urdf"));
  const ExperimentConfig again = fdcmac::load_experiment(moved + "/config.yaml");
  const std::string second = tmp.file("second");
  fdcmac::write_run(second, again, fdcmac::run_experiment(again));
  for (const char* f : {"config.yaml", "iterations.csv", "trace.csv", "arm_description.urdf"}) {
    CAPTURE(f);
    CHECK(fdcmac::read_file(moved + "/" + f) == fdcmac::read_file(second + "/" + f));
  }
}

TEST_CASE("an n-joint slotine_li run's config.yaml reads back: no two-link Γ or projection floor in it", "[description_config]") {
  // A sweep re-reads every run's config.yaml; the n-joint law refuses `adaptation` and
  // `param_floor` (test above), so its resolved config must not write them.
  const fdcmac::test::TempDir tmp("slotine-li-n-rerun");
  const ExperimentConfig c = parse("arm: {description: ../robots/three_link_planar.urdf}\n"
                                   "joint_task: {from: [0.3, -0.8, 0.5], to: [1.2, -1.6, 1.1], dwell: 1.0}\n"
                                   "iterations: 1\nsim: {dt: 0.002}\noutput: {trace_iterations: [1], trace_stride: 100}\n"
                                   "controller: {type: slotine_li, model: real}\n");
  const std::string dir = tmp.file("run");
  fdcmac::write_run(dir, c, fdcmac::run_experiment(c));
  const std::string written = fdcmac::read_file(dir + "/config.yaml");
  CHECK_THAT(written, Contains("  type: slotine_li\n") && Contains("  link_adaptation: [10, 10, 10]\n"));
  CHECK(written.find("  adaptation:") == std::string::npos);
  CHECK(written.find("param_floor") == std::string::npos);
  const ExperimentConfig again = fdcmac::load_experiment(dir + "/config.yaml");
  CHECK(fdcmac::to_yaml(again) == fdcmac::to_yaml(c));
}

TEST_CASE("arm.base and arm.tip take a chain out of a tree, written back to config.yaml", "[description_config]") {
  const ExperimentConfig c = parse("arm: {description: ../robots/franka_panda.urdf, tip: panda_link8}\n"
                                   "joint_task: {from: [0, -0.4, 0, -2, 0, 1.6, 0.8], to: [0.6, 0.2, 0.4, -1.5, 0.4, 2, 1.2]}\n"
                                   "controller: {type: computed_torque}\n");
  CHECK(c.described_arm().description.joints == 7);
  CHECK(c.described_arm().description.arm_chain.tip == "panda_link8");
  const std::string yaml = fdcmac::to_yaml(c);
  CHECK_THAT(yaml, Contains("tip: \"panda_link8\""));
  CHECK(yaml.find("lump_past_tip") == std::string::npos);
  CHECK(c.described_arm().description.load_arm(Eigen::Vector3d::Zero())->tip_link() == "panda_link8");
  // The model defaults to the arm's description and chain.
  CHECK(c.described_arm().description.load_model(Eigen::Vector3d::Zero())->tip_link() == "panda_link8");
}

TEST_CASE("robot description refusals are placed at their key", "[description_config][reliability]") {
  const auto refuses = [](const std::string& text, const std::string& what) {
    CAPTURE(text);
    CHECK_THROWS_WITH(parse(text), Contains(kSource + ":") && Contains(what));
  };
  const std::string task7 = "joint_task: {from: [0, -0.4, 0, -2, 0, 1.6, 0.8], to: [0.6, 0.2, 0.4, -1.5, 0.4, 2, 1.2]}\n";
  refuses("arm: {description: \"\"}\n", "arm.description: expected the path of a URDF robot description file, got an empty string");
  refuses("arm: {description: ../robots/franka_panda.urdf}\n" + task7,  // no `tip` given: at description
          "arm.description: " + fdcmac::test::source_path() + "/configs/robots/franka_panda.urdf: the description is a tree "
          "with no single tip below 'panda_link0'");
  refuses("arm: {description: ../robots/franka_panda.urdf, tip: hand}\n" + task7,
          "arm.tip: " + fdcmac::test::source_path() + "/configs/robots/franka_panda.urdf: the chain's tip 'hand' is no link");
  refuses("arm: {description: ../robots/franka_panda.urdf, base: panda_link9, tip: panda_link8}\n" + task7,
          "arm.base: " + fdcmac::test::source_path() + "/configs/robots/franka_panda.urdf: the chain's base 'panda_link9' is no link");
  refuses("arm: {tip: panda_link8}\n", "arm.tip: expected arm.description too");
  refuses(kThreeLink + "model: {tip: tool}\n", "model.tip: expected model.description too");
  // Joint 4 of the Panda lies in [-3.0718, -0.0698] rad.
  refuses("arm: {description: ../robots/franka_panda.urdf, tip: panda_link8}\n"
          "joint_task: {from: [0, -0.4, 0, 0.5, 0, 1.6, 0.8], to: [0.6, 0.2, 0.4, -1.5, 0.4, 2, 1.2]}\n",
          "joint_task.from: entry 4 = 0.5 rad is outside joint 4 ('panda_joint4')'s position limits [-3.0718, -0.0698]");
}

TEST_CASE("model.tip and model.lump_past_tip choose the model's chain, written back", "[description_config]") {
  const ExperimentConfig c = parse("arm: {description: ../robots/three_link_gripper.urdf, tip: hand}\n"
                                   "model: {description: ../robots/three_link_gripper.urdf, tip: hand, lump_past_tip: true}\n"
                                   "joint_task: {from: [0, 0, 0], to: [0.5, 0.5, 0.5]}\ncontroller: {type: computed_torque}\n");
  const std::string yaml = fdcmac::to_yaml(c);
  CHECK_THAT(yaml, Contains("model:\n") && Contains("lump_past_tip: true"));
  const auto arm = c.described_arm().description.load_arm(Eigen::Vector3d(0, 0, -9.81));
  const auto model = c.described_arm().description.load_model(Eigen::Vector3d(0, 0, -9.81));
  // The model carries the two 0.05 kg fingers in its hand, the arm ignores them: G1 at q = 0
  // differs by their moment about joint 1, 0.1 kg · 9.81 · 1.27 m.
  const Eigen::VectorXd q = Eigen::VectorXd::Zero(3);
  CHECK(model->gravity(q)(0) - arm->gravity(q)(0) == Approx(0.1 * 9.81 * 1.27).epsilon(1e-12));
}

// --- The plant options on a described arm (issue 22 item 2) ---

TEST_CASE("plant options on a described arm: per joint, a wrong length names the arm's joint count", "[description_config]") {
  const ExperimentConfig c = parse(kThreeLink +
                                   "plant:\n  friction: {viscous: 0.1, coulomb: [0.2, 0.3, 0.4]}\n  torque_limit: [10, 20, 30]\n"
                                   "  sensor_noise: {q_std: 1e-4}\n  disturbance: {type: constant, torque: [1, 2, 3]}\n"
                                   "  payload_schedule: {mass: 0.5}\n");
  const fdcmac::PlantOptionsT<fdcmac::VecX>& o = c.plant_config.options;
  CHECK(o.friction.viscous == fdcmac::VecX::Constant(3, 0.1));
  CHECK(o.friction.coulomb == (fdcmac::VecX(3) << 0.2, 0.3, 0.4).finished());
  CHECK(o.torque_limit == (fdcmac::VecX(3) << 10, 20, 30).finished());
  CHECK(o.sensor_noise.dq_std == fdcmac::VecX::Zero(3));
  CHECK(o.disturbance.torque == (fdcmac::VecX(3) << 1, 2, 3).finished());
  // Written back as lists of three.
  const std::string yaml = fdcmac::to_yaml(c);
  CHECK_THAT(yaml, Contains("  torque_limit: [10, 20, 30]\n"));
  CHECK_THAT(yaml, Contains("viscous: [0.1, 0.1, 0.1]"));
  CHECK_THAT(yaml, Contains("coulomb: [0.2, 0.3, 0.4]"));

  const auto error_of = [](const std::string& plant) {
    try {
      parse(kThreeLink + plant);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("<accepted>");
  };
  CHECK_THAT(error_of("plant:\n  torque_limit: [10, 20]\n"),
             Contains(kSource + ":5:17: plant.torque_limit: expected a number > 0 (each of the arm's 3 joints) or a list of 3 "
                                "such numbers"));
  CHECK_THAT(error_of("plant:\n  sensor_noise: {dq_std: [1, 2, 3, 4]}\n"),
             Contains(kSource + ":5:26: plant.sensor_noise.dq_std: expected a number >= 0 (each of the arm's 3 joints) or a list "
                                "of 3 such numbers"));
}

TEST_CASE("plant options on a described arm run, with their columns per joint", "[description_config][sim]") {
  ExperimentConfig c = parse(kThreeLink +
                             "iterations: 2\nsim: {dt: 0.001}\noutput: {trace_iterations: [2], trace_stride: 100}\n"
                             "plant:\n  torque_limit: [1e-3, 100, 100]\n  disturbance: {type: constant, torque: [0, 0, 0.01]}\n"
                             "  payload_schedule: {mass: 0.2, pick_at: 0.5, drop_at: 0.75}\n");
  const fdcmac::ExperimentResult r = fdcmac::run_experiment(c);
  REQUIRE(r.simulation.iterations.rows() == 2);
  const fdcmac::Table& it = r.simulation.iterations;
  const auto column = [](const fdcmac::Table& t, const std::string& name) {
    const auto at = std::find(t.columns.begin(), t.columns.end(), name);
    REQUIRE(at != t.columns.end());
    return static_cast<std::size_t>(at - t.columns.begin());
  };
  // Joint 1's limit of 1 mN·m is far below the swing's commanded |τ_1|: the applied torque stays within it.
  CHECK(it.at(1, column(it, "saturated_time_1_s")) > 1.0);
  CHECK(it.at(1, column(it, "rms_tau_1_Nm")) > 1e-2);
  CHECK(it.at(1, column(it, "rms_tau_applied_1_Nm")) <= 1e-3);
  column(it, "saturated_time_3_s");
  const fdcmac::Table& tr = r.simulation.trace;
  REQUIRE(tr.rows() == 120);
  const std::size_t dist = column(tr, "tau_dist_3_Nm");
  const std::size_t carried = column(tr, "carried_payload_kg");
  column(tr, "tau_applied_3_Nm");
  CHECK(tr.at(0, dist) == 0.01);
  CHECK(tr.at(10, carried) == 0.0);   // 1 s into the lap
  CHECK(tr.at(70, carried) == 0.2);   // 7 s: between 6 s and 9 s
}

TEST_CASE("replicates of a described arm with sensor noise draw their own streams", "[description_config][sim]") {
  const std::string text = kThreeLink + "iterations: 1\nsim: {dt: 0.002}\nplant: {sensor_noise: {q_std: 1e-3}}\n";
  auto rms = [&](int replicate) {
    ExperimentConfig c = parse(text + fmt::format("replicate: {}\n", replicate));
    const fdcmac::ExperimentResult r = fdcmac::run_experiment(c);
    const auto& cols = r.simulation.iterations.columns;
    const auto at = std::find(cols.begin(), cols.end(), "rms_q_err_1_rad");
    return r.simulation.iterations.at(0, static_cast<std::size_t>(at - cols.begin()));
  };
  const double a = rms(0), b = rms(1), again = rms(0);
  CHECK(a == again);
  CHECK(a != b);
  CHECK(a > 0.0);
}

TEST_CASE("plant.torque_limit: description takes the description's effort limits, refused where there are none", "[description_config]") {
  const ExperimentConfig ur5 = parse("arm: {description: ../robots/ur5.urdf}\njoint_task: {from: [0, -1, 1, 0, 0, 0], to: [0.5, -1.2, 1.3, 0.2, 0.3, 0.4]}\n"
                                     "plant: {torque_limit: description}\n");
  // ur5.urdf: <limit effort="150"> on each of its six joints.
  CHECK(ur5.plant_config.options.torque_limit == fdcmac::VecX::Constant(6, 150.0));
  CHECK_THAT(fdcmac::to_yaml(ur5), Contains("  torque_limit: [150, 150, 150, 150, 150, 150]\n"));
  const auto error_of = [](const std::string& text) {
    try {
      parse(text);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("<accepted>");
  };
  CHECK_THAT(error_of(kThreeLink + "plant: {torque_limit: description}\n"),
             Contains(kSource + ":4:23: plant.torque_limit: expected an effort limit > 0 on every joint of the description for "
                                "`description`, joint 1 (") &&
                 Contains(") has none"));
  CHECK_THAT(error_of("plant: {torque_limit: description}\n"),
             Contains(kSource + ":1:23: plant.torque_limit: expected a number > 0 (both joints) or a list of 2 such numbers on the "
                                "two-link arm; `description` takes the effort limits of arm.description"));
}

TEST_CASE("reliability: every angle of a config is refused beyond 1e6 rad at its key, and an angle plus 2 pi is the same reference",
          "[description_config][reliability][config][paths]") {
  // One rule (NumberRange::angle(), io/yaml_reader.hpp) for every angle a config gives: a phase
  // of 1e300 absorbs ω t (q_d constant, q̇_d moving), so beyond 1e6 rad it is refused at the key.
  const std::string arm = "arm: {description: ../robots/three_link_planar.urdf}\ncontroller: {type: computed_torque}\n";
  const auto refused = [&](const std::string& text, const std::string& where) {
    CAPTURE(text);
    CHECK_THAT(fdcmac::test::config_error_of([&] { parse(text); }),
               Contains(kSource + ":" + where) && Contains("expected a number in [-1000000, 1000000]"));
  };
  refused(arm + "joint_task: {from: [0, 0, 1.5e6], to: [0, 0, 0]}\n", "3:27: joint_task.from[2]");
  refused(arm + "task: {path: square, center: [0.55, 0.45], placement: {rotation: [0, 0, 1e7]}}\n", "3:73: task.placement.rotation[2]");
  refused(arm + "task: {path: square, center: [0.55, 0.45], placement: {tool_orientation: [0, 0, -1e300]}}\n",
          "3:81: task.placement.tool_orientation[2]");
  refused("plant: {disturbance: {type: sinusoid, amplitude: 1, frequency: 1, phase: [0, 1e300]}}\n", "1:78: plant.disturbance.phase[1]");
  refused("task: {path: circle, start_angle: 1e300}\n", "1:35: task.start_angle");
  refused("task: {path: joint_sinusoids, joints: [{offset: 1e300, terms: []}, {terms: []}]}\n", "1:49: task.joints[0].offset");
  CHECK_NOTHROW(parse("task: {path: circle, start_angle: -1e6}\n"));

  // Within the bound, an angle and the angle plus 2π (or plus 2π·k up to 1e6 rad) give the same
  // reference to rounding: sin is 2π-periodic, and the sum φ + ω t is kept to ulp(1e6) ≈ 1.2e-10.
  // Joint 3 of task.path: joint_sinusoids, 2 cycles per 12 s lap.
  const auto sines = [&](double phase) {
    return parse(arm + fmt::format("task: {{path: joint_sinusoids, period: 12, joints: [{{}}, {{}}, {{terms: [{{amplitude: 0.3, "
                                   "frequency: 0.16666666666666666, phase: {:.17g}}}]}}]}}\n", phase))
        .described_arm().cartesian_reference;
  };
  const double two_pi = 2.0 * fdcmac::kPi;
  const double near_limit = 0.7 + two_pi * std::floor((1e6 - 1.0) / two_pi);  // ≈ 999 999.6 rad
  REQUIRE(std::abs(near_limit) <= 1e6);
  const auto base = sines(0.7), turned = sines(0.7 + two_pi), far = sines(near_limit);
  for (double t : {0.0, 1.3, 5.0, 11.9}) {
    CAPTURE(t);
    // The hand value: 0.3 sin(2π·2t/12 + 0.7) and its derivatives.
    const double w = two_pi * 2.0 / 12.0;
    const auto r = base->reference->at(t);
    CHECK(r.q(2) == Approx(0.3 * std::sin(w * t + 0.7)).margin(1e-15));
    for (const auto* other : {&turned, &far}) {
      const double tol = other == &turned ? 1e-14 : 0.3 * 4e-10;  // amplitude × (rounding of 2π·k + ulp(1e6))
      const auto o = (*other)->reference->at(t);
      CHECK(o.q(2) == Approx(r.q(2)).margin(tol));
      CHECK(o.dq(2) == Approx(r.dq(2)).margin(tol * w));
      CHECK(o.ddq(2) == Approx(r.ddq(2)).margin(tol * w * w));
    }
  }
  // The circle's start angle: the same points.
  const auto circle = [&](double a) {
    const ExperimentConfig c = parse(fmt::format("task: {{path: circle, start_angle: {:.17g}}}\n", a));
    return fdcmac::make_path(c.path, c.task, c.closed_form().arm);
  };
  const auto c0 = circle(0.4), c1 = circle(0.4 + two_pi);
  for (double t : {0.0, 3.1, 7.7}) {
    CHECK((c1->cartesian(t).p - c0->cartesian(t).p).norm() < 1e-14);
    CHECK((c1->cartesian(t).dp - c0->cartesian(t).dp).norm() < 1e-14);
  }
}

TEST_CASE("reliability: a FIFO as a sweep's arm.description is read once per command, not once per run",
          "[description_config][reliability][cli]") {
  // Three runs name the same description; the FIFO has one writer, once: a second read would
  // block for ever, so the command runs under `timeout` and a regression fails instead of hanging.
  namespace fs = std::filesystem;
  const fdcmac::test::TempDir dir("description-fifo");
  const std::string fifo = dir.file("arm.fifo");
  REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
  fdcmac::test::write_text(dir.file("s.yaml"), "iterations: 1\narm: {description: arm.fifo}\n"
                                               "joint_task: {from: [0.3, -0.8, 0.5], to: [1.2, -1.6, 1.1], dwell: 1.0}\n"
                                               "sim: {dt: 0.005, control_period: 0.005}\noutput: {trace_stride: 100}\n"
                                               "controller: {type: computed_torque, gain: 5}\nsweep:\n  controller.gain: [1, 2, 3]\n");
  const std::string urdf = fdcmac::test::source_path() + "/configs/robots/three_link_planar.urdf";
  const std::string cmd = "(cat '" + urdf + "' > '" + fifo + "' &) ; timeout 60 '" + fdcmac::test::cli_path() + "' run '" +
                          dir.file("s.yaml") + "' --out '" + dir.file("out") + "' --quiet";
  const fdcmac::test::CommandResult r = fdcmac::test::run_shell(cmd, dir);
  INFO(r.output);
  REQUIRE(r.status == 0);  // 124: timed out on a second read
  // Every run got the same bytes: its copy is the description, byte for byte.
  const std::string bytes = fdcmac::test::read_text(urdf);
  std::size_t copies = 0;
  for (const auto& e : fs::recursive_directory_iterator(dir.file("out/s"))) {
    if (e.path().filename() != fdcmac::kArmDescriptionCopy) continue;
    CHECK(fdcmac::test::read_text(e.path().string()) == bytes);
    ++copies;
  }
  CHECK(copies == 3);
}

// Keys that do not apply to the arm kind are refused at their place, never read and ignored
// (issue 22 item 3): the closed form's masses and lengths with a description, the square's shape
// with joint_task, the closed-form law's Γ and box on any described arm (two_link.urdf too), a
// chain's per-segment Γ on the closed form. Through the CLI: exit 2, file:line:column, nothing
// written. ~0.5 s (eight refusals at load, no run).
TEST_CASE("run: keys of the other arm kind are refused at their place, exit 2, nothing written", "[description_config][cli]") {
  const fdcmac::test::TempDir dir("arm-kind-keys");
  const std::string three = "arm:\n  description: \"" + fdcmac::test::source_path() + "/configs/robots/three_link_planar.urdf\"\n";
  const std::string two = "arm:\n  description: \"" + fdcmac::test::source_path() + "/configs/robots/two_link.urdf\"\n";
  const std::string jt = "joint_task:\n  from: [0.3, -0.8, 0.5]\n  to: [1.2, -1.6, 1.1]\n";
  const std::string jt2 = "joint_task:\n  from: [0.3, -0.8]\n  to: [1.2, -1.6]\n";
  struct Case {
    std::string text, where, what;
  };
  const std::vector<Case> cases{
      {three + "  m1: 2\n" + jt, ":3:7:", "arm.m1: expected no `m1` with arm.description: the description gives the arm's masses"},
      {three + jt + "model:\n  l2: 0.5\n", ":7:7:", "model.l2: expected no `l2` with arm.description: the model is model.description"},
      {three + jt + "task:\n  side: 0.1\n", ":7:9:", "task.side: expected no `side` with joint_task"},
      {three + jt + "task:\n  section_time: 0.5\n  center: [0, 1]\n", ":8:11:", "task.center: expected no `center` with joint_task"},
      {three + jt + "task:\n  direction: cw\n", ":7:14:", "task.direction: expected no `direction` with joint_task"},
      {two + jt2 + "controller:\n  type: slotine_li\n  adaptation: 5\n", ":8:15:",
       "controller.adaptation: expected no `adaptation` with arm.description: it is the closed-form two-link law's"},
      {two + jt2 + "controller:\n  type: slotine_li\n  param_floor: 0.5\n", ":8:16:",
       "controller.param_floor: expected no `param_floor` with arm.description"},
      {"controller:\n  type: slotine_li\n  link_adaptation: 1\n", ":3:20:",
       "controller.link_adaptation: expected no `link_adaptation` on the closed-form two-link arm"},
  };
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const Case& c = cases[i];
    CAPTURE(c.text);
    const std::string config = dir.file(fmt::format("bad{}.yaml", i));
    fdcmac::test::write_text(config, c.text);
    const std::string out = dir.file(fmt::format("out{}", i));
    const auto r = fdcmac::test::run_cli("run \"" + config + "\" --out \"" + out + "\"", dir);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Contains(fmt::format("bad{}.yaml{}", i, c.where)) && Contains(c.what));
    CHECK_FALSE(std::filesystem::exists(out));
  }
}

// The resolved config of a described arm holds only keys that apply to it, and parses back to
// the same config; the closed form keeps every key it had.
TEST_CASE("the resolved config of a described arm holds only its keys", "[description_config]") {
  const std::string yaml = fdcmac::to_yaml(parse(kThreeLink + "task: {section_time: 0.5}\n"));
  CHECK_THAT(yaml, Contains("arm:\n  payload: 0\n  description: \"arm_description.urdf\"\ntask:\n  section_time: 0.5\njoint_task:\n"));
  for (const char* key : {"m1:", "m2:", "l1:", "l2:", "\nmodel:", "center:", "side:", "accel:", "direction:", "adaptation:"}) {
    CAPTURE(key);
    CHECK(yaml.find(key) == std::string::npos);
  }
  const fdcmac::test::TempDir tmp("described-roundtrip");
  const ExperimentConfig c = parse(kThreeLink);
  fdcmac::write_referenced_files(c, tmp.path().string());
  const std::string text = fdcmac::to_yaml(c);
  const ExperimentConfig again =
      fdcmac::parse_experiment(fdcmac::YamlDocument::from_string(text, tmp.path().string() + "/config.yaml"), "x");
  CHECK(fdcmac::to_yaml(again) == text);
  CHECK(again.task.section_time == c.task.section_time);
  CHECK(again.task.side == c.task.side);
  CHECK(again.task.accel == c.task.accel);
  // slotine_li on a described arm: Γ per segment, no closed-form Γ or box.
  const std::string sl = fdcmac::to_yaml(parse(
      "arm: {description: ../robots/two_link.urdf}\njoint_task: {from: [0.3, -0.8], to: [1.2, -1.6]}\ncontroller: {type: slotine_li}\n"));
  CHECK_THAT(sl, Contains("  link_adaptation: [10, 10, 10]\n"));
  CHECK(sl.find("adaptation: [") == sl.find("link_adaptation: [") + 5);
  CHECK(sl.find("param_floor") == std::string::npos);
  // The closed form: masses, lengths, the model and the square, as always; no link_adaptation.
  const std::string plain = fdcmac::to_yaml(parse("controller: {type: slotine_li}\n"));
  CHECK_THAT(plain, Contains("arm:\n  m1: 0.6\n  m2: 0.6\n  l1: 1\n  l2: 1\n  payload: 0\nmodel:\n  m1: 0.6\n"));
  CHECK_THAT(plain, Contains("  center: [0, 1.2]\n") && Contains("  param_floor: 0.2\n"));
  CHECK(plain.find("link_adaptation") == std::string::npos);
}

TEST_CASE("a parsed config holds the members of its arm kind only", "[description_config]") {
  // A described arm has no closed-form arm or model to read by mistake, and the two-link arm no
  // description: the other kind's accessor throws.
  const ExperimentConfig described = parse(kThreeLink);
  CHECK(described.described());
  CHECK(described.joints() == 3);
  CHECK_THROWS_AS(described.closed_form(), std::bad_variant_access);
  CHECK_THROWS_AS(described.plant(), std::bad_variant_access);
  CHECK_THROWS_AS(described.controller_setting(), std::bad_variant_access);
  const ExperimentConfig two_link = parse("controller: {type: computed_torque}\n");
  CHECK_FALSE(two_link.described());
  CHECK(two_link.joints() == 2);
  CHECK(two_link.closed_form().arm.l1 == 1.0);  // SPEC §1
  CHECK_THROWS_AS(two_link.described_arm(), std::bad_variant_access);
  CHECK(fdcmac::referenced_files(two_link).empty());
}
