// Tests for fdcmac::JointTask (lib/fdcmac/task/joint_task.hpp): the min-jerk cycle against
// hand values of the quintic, continuity across segments and laps, q̇d and q̈d against finite
// differences of qd, sinusoids per joint, and the constructor's checks.
#include "fdcmac/task/joint_task.hpp"

#include <cmath>

#include <catch2/catch.hpp>

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using fdcmac::JointTask;
using fdcmac::MinJerkCycle;
using fdcmac::SinusoidSum;
using fdcmac::SinusoidTerm;

TEST_CASE("JointTask min-jerk cycle: rest, midpoint and end of each move", "[joint_task]") {
  // Two points, lap 4 s: segments of 2 s, dwell 0.5 s, move 1.5 s.
  const JointTask task(4.0, {MinJerkCycle{{0.2, 1.0}, 0.5}});
  REQUIRE(task.joints() == 1);
  // Dwell at p0.
  CHECK(task.joint(0, 0.25).s == 0.2);
  CHECK(task.joint(0, 0.25).ds == 0.0);
  // Mid-move, τ = 1/2: s = 1/2, s' = 30/16, s'' = 0.
  const auto mid = task.joint(0, 0.5 + 0.75);
  CHECK_THAT(mid.s, WithinAbs(0.2 + 0.8 * 0.5, 1e-15));
  CHECK_THAT(mid.ds, WithinAbs(0.8 * (30.0 / 16.0) / 1.5, 1e-14));
  CHECK_THAT(mid.dds, WithinAbs(0.0, 1e-13));
  // τ = 1/4: s = 10/64 − 15/256 + 6/1024, s'' = 60·(1/4)(3/4)(1/2).
  const auto quarter = task.joint(0, 0.5 + 0.375);
  CHECK_THAT(quarter.s, WithinAbs(0.2 + 0.8 * (10.0 / 64 - 15.0 / 256 + 6.0 / 1024), 1e-15));
  CHECK_THAT(quarter.dds, WithinAbs(0.8 * (60.0 * 0.25 * 0.75 * 0.5) / (1.5 * 1.5), 1e-13));
  // At p1 from 2 s, back to p0 by 4 s, the next lap the same.
  CHECK_THAT(task.joint(0, 2.25).s, WithinAbs(1.0, 1e-15));
  CHECK_THAT(task.joint(0, 3.999999).s, WithinAbs(0.2, 1e-12));
  CHECK_THAT(task.joint(0, 4.0 + 1.25).s, WithinAbs(mid.s, 1e-14));
}

TEST_CASE("JointTask q̇d and q̈d are the time derivatives of qd, per joint", "[joint_task]") {
  SinusoidSum sines;
  sines.offset = -0.3;
  sines.terms = {SinusoidTerm{0.4, 0.25, 0.1}, SinusoidTerm{0.1, 0.75, -1.0}};
  const JointTask task(4.0, {MinJerkCycle{{0.0, 1.2, -0.5}, 0.2}, sines});
  REQUIRE(task.joints() == 2);
  const double h = 1e-5;
  for (double t = 0.01; t < 9.0; t += 0.137) {
    CAPTURE(t);
    const auto r = task.at(t);
    const auto a = task.at(t - h);
    const auto b = task.at(t + h);
    for (int i = 0; i < 2; ++i) {
      CHECK_THAT(r.dq(i), WithinAbs((b.q(i) - a.q(i)) / (2 * h), 1e-7));
      CHECK_THAT(r.ddq(i), WithinAbs((b.dq(i) - a.dq(i)) / (2 * h), 1e-6));
    }
    // Periodic with the lap.
    const auto next = task.at(t + 4.0);
    CHECK_THAT(next.q(0), WithinAbs(r.q(0), 1e-12));
    CHECK_THAT(next.q(1), WithinAbs(r.q(1), 1e-12));
  }
  // The sinusoid joint: s(0) = offset + Σ A sin φ.
  CHECK_THAT(task.at(0.0).q(1), WithinAbs(-0.3 + 0.4 * std::sin(0.1) + 0.1 * std::sin(-1.0), 1e-15));
}

TEST_CASE("JointTask rejects bad laps, cycles and dwells", "[joint_task]") {
  CHECK_THROWS_WITH(JointTask(0.0, {MinJerkCycle{{0.0, 1.0}, 0.0}}), Contains("lap_time must be finite and > 0"));
  CHECK_THROWS_WITH(JointTask(1.0, {}), Contains("no joint signal"));
  CHECK_THROWS_WITH(JointTask(1.0, {MinJerkCycle{{0.0}, 0.0}}), Contains("joint 1 min-jerk cycle needs at least 2 points"));
  CHECK_THROWS_WITH(JointTask(1.0, {MinJerkCycle{{0.0, 1.0}, 0.5}}), Contains("dwell 0.5 s must be in [0, 0.5)"));
}
