// The joints' speed against the description's velocity limits (sim/velocity_limit_columns.hpp),
// on a run that crosses a limit: the gripper arm's joint 1 (limit 3 rad/s) on a min-jerk swing
// whose peak speed 15/8 · Δ / T_m is 3.75 rad/s, under computed torque with the real model (so
// q̇ follows q̇d), against the closed form of the quintic; and no column on an arm without limits.
#include <algorithm>
#include <cmath>
#include <string>

#include <catch2/catch.hpp>

#include "fdcmac/experiment/experiment.hpp"
#include "test_paths.hpp"

using Catch::Matchers::WithinAbs;

namespace {

fdcmac::ExperimentConfig vlc_parse(const std::string& text) {
  return fdcmac::parse_experiment(fdcmac::YamlDocument::from_string(text, fdcmac::test::source_path() + "/configs/examples/inline.yaml"),
                                  "inline");
}

// Lap 12 · 0.25 = 3 s: two moves of T_m = 1.5 − 0.5 = 1 s. Joint 1 swings Δ = 2 rad.
const std::string kSwing =
    "iterations: 1\ntask: {section_time: 0.25}\noutput: {trace_iterations: [1], trace_stride: 1000}\n"
    "joint_task: {from: [-1.0, 0.2, 0.1], to: [1.0, 0.7, 0.4], dwell: 0.5}\n"
    "controller: {type: computed_torque, gain: 20}\n";

}  // namespace

TEST_CASE("velocity limits: a swing past joint 1's limit, per lap, against the quintic's closed form", "[velocity_limit_columns][sim]") {
  const fdcmac::ExperimentResult r = fdcmac::run_experiment(vlc_parse("arm: {description: ../robots/three_link_gripper.urdf, tip: hand}\n" + kSwing));
  const fdcmac::Table& it = r.simulation.iterations;
  REQUIRE(it.rows() == 1);
  const std::size_t ratio = it.column("max_velocity_limit_ratio"), over = it.column("velocity_over_limit_time_s");
  REQUIRE(ratio < it.columns.size());
  REQUIRE(over < it.columns.size());
  // q̇d peaks at Δ s'(½)/T_m = 2 · 15/8 = 3.75 rad/s, 1.25 × the 3 rad/s limit (joints 2, 3 stay
  // below theirs: 0.94 and 0.56 rad/s). |q̇d| > 3 while 30τ²(1 − τ)² > v T_m / Δ = 1.5, i.e.
  // τ(1 − τ) > c = √(1.5/30): for T_m √(1 − 4c) s in each of the lap's two moves.
  const double c = std::sqrt(1.5 / 30.0);
  const double over_by_hand = 2.0 * 1.0 * std::sqrt(1.0 - 4.0 * c);  // 0.6498 s
  CAPTURE(it.at(0, ratio), it.at(0, over), over_by_hand);
  // The tracking error of computed torque with the real model (gain 20) is below 1e-3 rad/s
  // here; a step is 1 ms, so the time over the limit is within a few steps of the closed form.
  CHECK_THAT(it.at(0, ratio), WithinAbs(1.25, 1e-3));
  CHECK_THAT(it.at(0, over), WithinAbs(over_by_hand, 5e-3));
  // The three-link planar arm's description gives no velocity limits: no such columns.
  const fdcmac::ExperimentResult plain = fdcmac::run_experiment(vlc_parse("arm: {description: ../robots/three_link_planar.urdf}\n" + kSwing));
  CHECK(plain.simulation.iterations.column("max_velocity_limit_ratio") == plain.simulation.iterations.columns.size());
}
