// task.path: joint_sinusoids and task.path_schedule on an arm from a description (issue 22, step
// 11): the sinusoid reference on six joints against its closed form q_j(t) and derivatives, a
// scheduled switch on a UR5 run that changes the reference exactly at the lap boundary, and the
// new refusals at their file:line:column (exit 2, nothing written).
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/experiment/cartesian_reference.hpp"
#include "fdcmac/io/config_error.hpp"
#include "fdcmac/io/yaml_reader.hpp"
#include "fdcmac/task/circle_path.hpp"
#include "fdcmac/task/path_placement.hpp"
#include "fdcmac/task/square_task.hpp"
#include "test_paths.hpp"
#include "test_util.hpp"

using Catch::Matchers::Contains;
using fdcmac::ConfigError;
using fdcmac::ExperimentConfig;

namespace {

const std::string kSource = fdcmac::test::source_path() + "/configs/examples/inline.yaml";

ExperimentConfig every_arm_parse(const std::string& text) {
  return fdcmac::parse_experiment(fdcmac::YamlDocument::from_string(text, kSource), "inline");
}

std::string every_arm_error(const std::string& text) {
  try {
    every_arm_parse(text);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(accepted)";
}

// Six joints' sums: joint j has offset o_j and the terms (A, f, φ) below, f in cycles per 12 s.
struct Term {
  double amplitude, cycles, phase;
};
const std::vector<double> kOffsets{0.0, -1.5708, 1.5708, -1.5708, -1.5708, 0.0};
const std::vector<std::vector<Term>> kTerms{{{0.4, 1, 0.0}},
                                            {{0.2, 1, 0.5}},
                                            {{0.3, 2, 0.0}},
                                            {{0.3, 1, 1.0}},
                                            {{0.3, 2, 2.0}},
                                            {{0.5, 1, 0.0}, {0.1, 3, 0.0}}};

std::string six_sinusoids(double scale = 1.0) {
  std::string joints;
  for (std::size_t j = 0; j < kOffsets.size(); ++j) {
    std::string terms;
    for (const Term& t : kTerms[j]) {
      terms += fmt::format("{}{{amplitude: {}, frequency: {}, phase: {}}}", terms.empty() ? "" : ", ", scale * t.amplitude,
                           t.cycles / 12.0, t.phase);
    }
    joints += fmt::format("{}{{offset: {}, terms: [{}]}}", joints.empty() ? "" : ", ", kOffsets[j], terms);
  }
  return "[" + joints + "]";
}

const std::string kUr5Sinusoids = "arm: {description: ../robots/ur5.urdf}\ncontroller: {type: computed_torque, gain: 20, model: real}\n";

}  // namespace

TEST_CASE("joint sinusoids on six joints are their closed form q_j(t), its derivatives, and repeat every lap", "[paths]") {
  const ExperimentConfig c = every_arm_parse(kUr5Sinusoids + "task: {path: joint_sinusoids, period: 12, joints: " + six_sinusoids() + "}\n");
  REQUIRE(c.described_arm().cartesian.given);
  CHECK_FALSE(c.described_arm().cartesian.placed);
  REQUIRE(c.described_arm().cartesian_reference);
  const fdcmac::JointReferenceSource& ref = *c.described_arm().cartesian_reference->reference;
  REQUIRE(ref.joints() == 6);
  CHECK(ref.lap_time() == 12.0);
  const double two_pi = 2.0 * std::acos(-1.0);
  for (double t : {0.0, 0.37, 3.1, 7.77, 11.999}) {
    CAPTURE(t);
    const fdcmac::JointReferenceT<fdcmac::VecX> r = ref.at(t);
    const fdcmac::JointReferenceT<fdcmac::VecX> next_lap = ref.at(t + 24.0);
    for (int j = 0; j < 6; ++j) {
      CAPTURE(j);
      double q = kOffsets[static_cast<std::size_t>(j)], dq = 0.0, ddq = 0.0;
      for (const Term& term : kTerms[static_cast<std::size_t>(j)]) {
        const double w = two_pi * term.cycles / 12.0;  // rad/s
        q += term.amplitude * std::sin(w * t + term.phase);
        dq += term.amplitude * w * std::cos(w * t + term.phase);
        ddq -= term.amplitude * w * w * std::sin(w * t + term.phase);
      }
      CHECK(std::abs(r.q(j) - q) < 1e-14);
      CHECK(std::abs(r.dq(j) - dq) < 1e-14);
      CHECK(std::abs(r.ddq(j) - ddq) < 1e-13);
      CHECK(std::abs(next_lap.q(j) - q) < 1e-12);  // two laps later: the same point of the lap
    }
  }
  // The resolved config holds the six sums, and no placement (nothing is placed).
  const std::string yaml = fdcmac::to_yaml(c);
  CHECK(yaml.find("placement") == std::string::npos);
  CHECK_THAT(yaml, Contains("  path: joint_sinusoids\n") &&
                       Contains("joints: [{offset: 0, terms: [{amplitude: 0.4, frequency: 0.08333333333333333, phase: 0}]}, "
                                "{offset: -1.5708, terms: [{amplitude: 0.2,"));
}

TEST_CASE("joint sinusoids on an arm from a description: a wrong length, joint limits and placement are refused at their key",
          "[paths][reliability]") {
  // Two entries on six joints: the arm's joint count is named.
  CHECK_THAT(every_arm_error(kUr5Sinusoids + "task: {path: joint_sinusoids, joints: [{offset: 0}, {offset: 0}]}\n"),
             Contains(kSource + ":3:39: task.joints: expected 6 entries (one per joint of the 6-joint arm), got 2"));
  // The UR5's joints are limited to ±2π: an offset of 6.2 plus 0.4 leaves it (joint 1 peaks at 6.6 rad at t = 3 s).
  CHECK_THAT(every_arm_error(kUr5Sinusoids + "task: {path: joint_sinusoids, period: 12, joints: [{offset: 6.2, terms: [{amplitude: 0.4, "
                                    "frequency: 0.08333333333333333}]}, {}, {}, {}, {}, {}]}\n"),
             Contains(kSource + ":3:51: task.joints: the reference leaves joint 1 ('joint1')'s position limits "
                                "[-6.283185307179586, 6.283185307179586]"));
  // Joint sinusoids have nothing to place.
  CHECK_THAT(every_arm_error(kUr5Sinusoids + "task: {path: joint_sinusoids, joints: " + six_sinusoids() + ", placement: {origin: [0, 0, 0]}}\n"),
             Contains(kSource + ":3:") && Contains("task.placement: expected no task.placement: joint_sinusoids is a joint-space path"));
  // A frequency that does not repeat with the lap, on joint 3.
  CHECK_THAT(every_arm_error(kUr5Sinusoids + "task: {path: joint_sinusoids, joints: [{}, {}, {terms: [{amplitude: 0.1, frequency: 0.1}]}, "
                                    "{}, {}, {}]}\n"),
             Contains("task.joints: JointSinusoidsPath: joint 3 term 1: frequency 0.1 Hz makes 1.2"));
}

namespace {

const std::string kUr5Placed =
    "arm: {description: ../robots/ur5.urdf}\n"
    "controller: {type: computed_torque, gain: 200, model: real, feedforward: true}\n"
    "iterations: 2\n"
    "output: {trace_iterations: [1, 2], trace_stride: 1}\n"
    "task:\n"
    "  path: square\n"
    "  center: [0, 0]\n"
    "  placement: {origin: [-0.49, -0.11, 0.35], tool_orientation: [3.141592653589793, 0, 1.5707963267948966], "
    "start: [0, -1.5708, 1.5708, -1.5708, -1.5708, 0]}\n"
    "  path_schedule:\n";

const std::string kCircleEntry =
    "    - {from_iteration: 2, path: circle, center: [0, 0], radius: 0.14142135623730951, period: 12, "
    "start_angle: -2.356194490192345}\n";

}  // namespace

TEST_CASE("a path schedule on the UR5 switches the placed reference at the lap boundary", "[paths][sim]") {
  const ExperimentConfig c = every_arm_parse(kUr5Placed + kCircleEntry);
  REQUIRE(c.described_arm().cartesian_reference);
  REQUIRE(c.described_arm().cartesian_reference->schedule.size() == 1);
  const fdcmac::ExperimentResult r = fdcmac::run_experiment(c);
  REQUIRE_FALSE(r.simulation.status.diverged);
  const fdcmac::Table& tr = r.simulation.trace;
  const std::size_t it = tr.column("iteration"), t = tr.column("t_s");
  const std::size_t x = tr.column("x_des_m"), y = tr.column("y_des_m"), z = tr.column("z_des_m");
  // The placed points from independent closed forms: the thesis's square (SquareTask, its own
  // arithmetic, SPEC §2; the n-joint arm follows it as a polygon) about its default centre
  // (0, 1.2) shifted to (0, 0), and the circle c + r [cos θ, sin θ].
  const fdcmac::SquareTask square(fdcmac::SquareTaskParams{}, fdcmac::ArmParams{});
  fdcmac::CircleParams circle;
  circle.center = fdcmac::Vec2(0, 0);
  circle.radius = 0.14142135623730951;
  circle.start_angle = -2.356194490192345;
  const auto circle_path = fdcmac::make_circle_path(circle);
  const fdcmac::PathPlacement& placement = c.described_arm().cartesian.placement;
  int rows_of[3] = {0, 0, 0};
  double worst = 0.0;
  for (std::size_t row = 0; row < tr.rows(); ++row) {
    const int lap = static_cast<int>(tr.at(row, it));
    const double tl = tr.at(row, t) - 12.0 * (lap - 1);
    const Eigen::Vector3d p(tr.at(row, x), tr.at(row, y), tr.at(row, z));
    fdcmac::CartesianReference expected = lap == 2 ? circle_path->cartesian(tl) : square.cartesian(tl);
    if (lap != 2) expected.p -= fdcmac::Vec2(0, 1.2);
    worst = std::max(worst, (p - fdcmac::place(placement, expected).p).norm());
    ++rows_of[lap];
  }
  CHECK(rows_of[1] == 12000);
  CHECK(rows_of[2] == 12000);
  CHECK(worst < 1e-9);  // FK of the IK's qd, solved to ik_tolerance 1e-10
  // The two laps differ where the paths do: at tl = 3 s the square is at its corner (0.1, −0.1),
  // the circle at (0.1414 cos(−3π/4 + 2π σ), …) elsewhere.
  auto row_at = [&](int lap, double tl) {
    for (std::size_t row = 0; row < tr.rows(); ++row) {
      if (static_cast<int>(tr.at(row, it)) == lap && std::abs(tr.at(row, t) - 12.0 * (lap - 1) - tl) < 1e-9) return row;
    }
    FAIL("no trace row at lap " << lap << ", t = " << tl);
    return std::size_t{0};
  };
  const std::size_t a = row_at(1, 3.0), b = row_at(2, 3.0);
  const Eigen::Vector3d pa(tr.at(a, x), tr.at(a, y), tr.at(a, z)), pb(tr.at(b, x), tr.at(b, y), tr.at(b, z));
  CHECK((pa - pb).norm() > 0.01);
  // Computed torque with the real model tracks both laps (the state carried on at the switch).
  const fdcmac::Table& laps = r.simulation.iterations;
  for (std::size_t lap = 0; lap < 2; ++lap) CHECK(laps.at(lap, laps.column("max_pos_err_m")) < 1e-4);
}

TEST_CASE("a path schedule on an arm from a description: each entry is checked at load at its own lines", "[paths][reliability]") {
  // An entry beyond the UR5's reach (a circle of 2 m): blamed on that entry's path key.
  const std::string far = "    - {from_iteration: 2, path: circle, center: [0, 0], radius: 2, period: 12}\n";
  CHECK_THAT(every_arm_error(kUr5Placed + far),
             Contains(kSource + ":10:") && Contains("task.path_schedule[0].path: the circle path is not trackable by"));
  // A later entry with a wrong joint count of sinusoids: blamed on that entry's joints.
  CHECK_THAT(every_arm_error(kUr5Placed + kCircleEntry + "    - {from_iteration: 3, path: joint_sinusoids, joints: [{}, {}]}\n"),
             Contains(kSource + ":11:") && Contains("task.path_schedule[1].joints: expected 6 entries (one per joint of the 6-joint arm), got 2"));
  // A schedule without task.path: joint_task is a reference of its own.
  CHECK_THAT(every_arm_error(kUr5Sinusoids + "joint_task: {from: [0, 0, 0, 0, 0, 0], to: [0.1, 0.1, 0.1, 0.1, 0.1, 0.1]}\n"
                                    "task: {path_schedule: [{from_iteration: 2, path: square}]}\n"),
             Contains(kSource + ":4:") && Contains("task.path_schedule: expected task.path too"));
}

namespace {

// `fdcmac run` on `text` (the UR5's description path made absolute): exit 2, `message` at `line`
// of the file in its output, nothing written.
void paths_refused_by_run(std::string text, int line, const std::string& message) {
  fdcmac::test::TempDir dir("fdcmac-paths-n");
  const std::string relative = "../robots/ur5.urdf";
  text.replace(text.find(relative), relative.size(), fdcmac::test::source_path() + "/configs/robots/ur5.urdf");
  fdcmac::test::write_text(dir.file("c.yaml"), text);
  const std::string out = dir.file("out");
  const auto r = fdcmac::test::run_cli("run \"" + dir.file("c.yaml") + "\" --out \"" + out + "\"", dir);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Contains(dir.file("c.yaml") + ":" + std::to_string(line) + ":") && Contains(message));
  CHECK_FALSE(std::filesystem::exists(out));
}

}  // namespace

TEST_CASE("fdcmac run refuses an untrackable schedule entry with exit 2, its place, and writes nothing", "[paths][reliability][cli]") {
  paths_refused_by_run(kUr5Placed + "    - {from_iteration: 2, path: circle, center: [0, 0], radius: 2, period: 12}\n", 10,
                         "task.path_schedule[0].path: the circle path is not trackable");
}

TEST_CASE("task.min_abs_sin_q2 is refused on an arm from a description: exit 2, its place, nothing written",
          "[paths][reliability][cli]") {
  // The two-link singularity margin (|sin q2|) has no meaning on a chain: refused, not ignored.
  CHECK_THAT(every_arm_error(kUr5Sinusoids + "task: {path: joint_sinusoids, period: 12, joints: " + six_sinusoids() +
                             ", min_abs_sin_q2: 0.1}\n"),
             Contains(kSource + ":3:") && Contains("task.min_abs_sin_q2: expected no min_abs_sin_q2 with arm.description"));
  // ... in a schedule entry too, at the entry's key.
  CHECK_THAT(every_arm_error(kUr5Sinusoids + "task:\n  path: joint_sinusoids\n  period: 12\n  joints: " + six_sinusoids() +
                             "\n  path_schedule:\n    - {from_iteration: 2, path: joint_sinusoids, period: 12, min_abs_sin_q2: 0.1, joints: " +
                             six_sinusoids() + "}\n"),
             Contains(kSource + ":8:") && Contains("task.path_schedule[0].min_abs_sin_q2: expected no min_abs_sin_q2"));
  // Not written in a described arm's resolved config (so it parses back); the two-link arm keeps it.
  const std::string described = fdcmac::to_yaml(every_arm_parse(kUr5Sinusoids + "task: {path: joint_sinusoids, period: 12, joints: " +
                                                                six_sinusoids() + "}\n"));
  CHECK(described.find("min_abs_sin_q2") == std::string::npos);
  CHECK(described.find("max_speed: 1\n") != std::string::npos);
  CHECK_THAT(fdcmac::to_yaml(every_arm_parse("task: {path: circle, radius: 0.1}\n")), Contains("  min_abs_sin_q2: 0.05\n"));

  paths_refused_by_run(kUr5Sinusoids + "task: {path: joint_sinusoids, period: 12, min_abs_sin_q2: 0.1, joints: " + six_sinusoids() + "}\n",
                         3, "task.min_abs_sin_q2: expected no min_abs_sin_q2 with arm.description");
}
