// Tests for fdcmac::SquareTask (lib/fdcmac/task/square_task.hpp): the SPEC §2 square, its timing
// and continuity, periodicity, direction, the joint reference against finite differences and
// the reference IK value, and the constructor's error cases.
#include "fdcmac/task/square_task.hpp"

#include <cmath>
#include <stdexcept>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "fdcmac/model/arm_kinematics.hpp"
#include "reference_data.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using fdcmac::ArmParams;
using fdcmac::CartesianReference;
using fdcmac::JointReference;
using fdcmac::SquareTask;
using fdcmac::SquareTaskParams;
using fdcmac::Vec2;
using fdcmac::Json;
using fdcmac::test::check_close;
using fdcmac::test::reference_values;
using fdcmac::test::to_vec2;

namespace {

SquareTaskParams clockwise() {
  SquareTaskParams p;
  p.counter_clockwise = false;
  return p;
}

}  // namespace

TEST_CASE("SquareTask corners and timing are those of SPEC §2", "[task]") {
  const SquareTask task(SquareTaskParams{}, ArmParams{});
  CHECK(task.side_time() == 3.0);
  CHECK(task.lap_time() == 12.0);
  const Vec2 expected[4] = {Vec2(-0.1, 1.1), Vec2(0.1, 1.1), Vec2(0.1, 1.3), Vec2(-0.1, 1.3)};
  for (int k = 0; k < 4; ++k) {
    CAPTURE(k);
    check_close(task.corner(k), expected[k], 0.0, 1e-15);
    // The end effector is at corner k, at rest, at t = 3k s.
    const CartesianReference c = task.cartesian(3.0 * k);
    check_close(c.p, expected[k], 0.0, 1e-15);
    CHECK(c.dp == Vec2::Zero());
  }
  // ...and back at corner 0 at the end of the lap.
  check_close(task.cartesian(12.0).p, expected[0], 0.0, 1e-15);
  CHECK_THROWS_AS(task.corner(4), std::out_of_range);
  CHECK_THROWS_AS(task.corner(-1), std::out_of_range);
}

TEST_CASE("SquareTask clockwise visits the corners in the reverse order", "[task]") {
  const SquareTask task(clockwise(), ArmParams{});
  const Vec2 expected[4] = {Vec2(-0.1, 1.1), Vec2(-0.1, 1.3), Vec2(0.1, 1.3), Vec2(0.1, 1.1)};
  for (int k = 0; k < 4; ++k) {
    CAPTURE(k);
    check_close(task.corner(k), expected[k], 0.0, 1e-15);
    check_close(task.cartesian(3.0 * k).p, expected[k], 0.0, 1e-15);
  }
  // Mid first side, moving +y at full speed.
  check_close(task.cartesian(1.5).dp, Vec2(0.0, 0.1), 0.0, 1e-15);
}

TEST_CASE("SquareTask position and velocity are continuous at every section boundary",
          "[task]") {
  // Across t_b ± δ, δ = 1e-9: |Δp| ≤ 2δ·0.1 m/s and |Δṗ| ≤ 2δ·0.1 m/s² for a continuous
  // reference, i.e. ≤ 2e-10, plus rounding ~1e-16. Bound 1e-9; a wrong offset jumps by ≥ 5 mm.
  constexpr double delta = 1e-9;
  for (const SquareTaskParams& params : {SquareTaskParams{}, clockwise()}) {
    const SquareTask task(params, ArmParams{});
    for (int n = 1; n <= 24; ++n) {  // two laps' worth of boundaries, including the lap end
      const double tb = n * params.section_time;
      CAPTURE(params.counter_clockwise, tb);
      const CartesianReference before = task.cartesian(tb - delta);
      const CartesianReference after = task.cartesian(tb + delta);
      CHECK((after.p - before.p).norm() < 1e-9);
      CHECK((after.dp - before.dp).norm() < 1e-9);
    }
  }
}

TEST_CASE("SquareTask acceleration is +a, 0, -a along each side and speed peaks at 0.1 m/s",
          "[task]") {
  const SquareTask task(SquareTaskParams{}, ArmParams{});
  // Counter-clockwise side directions from SPEC §2: +x, +y, −x, −y.
  const Vec2 dir[4] = {Vec2(1, 0), Vec2(0, 1), Vec2(-1, 0), Vec2(0, -1)};
  const double sign[3] = {1.0, 0.0, -1.0};
  for (int k = 0; k < 4; ++k) {
    for (int s = 0; s < 3; ++s) {
      for (double frac : {0.01, 0.5, 0.99}) {
        const double t = 3.0 * k + s + frac;
        CAPTURE(k, s, t);
        check_close(task.cartesian(t).ddp, 0.1 * sign[s] * dir[k], 0.0, 1e-15);
      }
    }
  }
  double peak = 0.0;
  for (int i = 0; i <= 12000; ++i) {
    peak = std::max(peak, task.cartesian(i * 1e-3).dp.norm());
  }
  CHECK_THAT(peak, WithinAbs(0.1, 1e-15));
  // Halfway along each side (t = 3k + 1.5) the end effector is at the side's midpoint.
  check_close(task.cartesian(1.5).p, Vec2(0.0, 1.1), 0.0, 1e-15);
  check_close(task.cartesian(4.5).p, Vec2(0.1, 1.2), 0.0, 1e-15);
}

TEST_CASE("SquareTask is periodic over laps", "[task]") {
  // Dyadic times make t + 12k exact, so fmod returns t and the references are bit-identical;
  // 2.7 and 9.1 are not dyadic and t + 12k rounds by ≤ ulp(600) ≈ 1.1e-13 s, moving p by
  // ≤ 0.1 m/s · 1.1e-13 s: bound 1e-13.
  const SquareTask task(SquareTaskParams{}, ArmParams{});
  for (double t : {0.0, 0.375, 1.25, 4.5, 7.75, 10.875, 11.9990234375, 2.7, 9.1}) {
    const CartesianReference c0 = task.cartesian(t);
    const JointReference j0 = task.joint(t);
    for (int k : {1, 2, 7, 49}) {
      const double tk = t + k * task.lap_time();
      CAPTURE(t, k);
      const CartesianReference ck = task.cartesian(tk);
      check_close(ck.p, c0.p, 0.0, 1e-13);
      check_close(ck.dp, c0.dp, 0.0, 1e-13);
      check_close(ck.ddp, c0.ddp, 0.0, 0.0);
      check_close(task.joint(tk).q, j0.q, 0.0, 1e-12);
    }
  }
}

TEST_CASE("SquareTask joint reference starts at the reference IK of the first corner",
          "[task]") {
  const SquareTask task(SquareTaskParams{}, ArmParams{});
  const Json& ik = reference_values()["ik"];
  bool found = false;
  for (std::size_t i = 0; i < ik.size(); ++i) {
    if (to_vec2(ik[i]["x"]) == Vec2(-0.1, 1.1)) {
      found = true;
      const JointReference j = task.joint(0.0);
      check_close(j.q, to_vec2(ik[i]["q"]), 1e-12, 1e-15);
      CHECK(j.dq == Vec2::Zero());
    }
  }
  CHECK(found);
}

TEST_CASE("SquareTask joint rates match finite differences of the joint reference", "[task]") {
  // Central differences with h = 1e-6 at times ≥ 0.125 s from any section boundary (q̈d jumps
  // there). q̇d vs FD of qd: rounding ε |q| / h ≈ 6e-10, truncation h²/6 |q'''| negligible;
  // measured max 3.0e-10 rad/s, bound 3e-9. q̈d vs FD of q̇d: rounding of q̇d (through IK and
  // J⁻¹, ~1e-16 each) over 2h; measured max 1.0e-10 rad/s², bound 1e-9. The J̇ q̇ term of q̈d
  // reaches 1.1e-2 rad/s² on this path, so dropping it fails by far.
  constexpr double h = 1e-6;
  for (const SquareTaskParams& params : {SquareTaskParams{}, clockwise()}) {
    const SquareTask task(params, ArmParams{});
    for (int i = 0; i < 48; ++i) {
      const double t = 0.125 + 0.25 * i;
      CAPTURE(params.counter_clockwise, t);
      const JointReference j = task.joint(t);
      const JointReference jp = task.joint(t + h);
      const JointReference jm = task.joint(t - h);
      const double e_dq = (j.dq - (jp.q - jm.q) / (2.0 * h)).cwiseAbs().maxCoeff();
      const double e_ddq = (j.ddq - (jp.dq - jm.dq) / (2.0 * h)).cwiseAbs().maxCoeff();
      CHECK(e_dq < 3e-9);
      CHECK(e_ddq < 1e-9);
      // And the joint reference maps back onto the Cartesian one.
      check_close(fdcmac::forward_kinematics(ArmParams{}, j.q), task.cartesian(t).p, 0.0, 1e-15);
    }
  }
}

TEST_CASE("SquareTask rejects inconsistent timing and invalid numbers", "[task]") {
  SquareTaskParams p;
  p.accel = 0.2;  // implies side 0.4 m
  CHECK_THROWS_AS(SquareTask(p, ArmParams{}), std::invalid_argument);
  CHECK_THROWS_WITH(SquareTask(p, ArmParams{}),
                    Contains("side = 0.2") && Contains("accel = 0.2") &&
                        Contains("section_time = 1") && Contains("= 0.4"));
  // Consistent but non-default: 2 · 0.05 · 2² = 0.4 m, section_time 2 s, lap 24 s.
  SquareTaskParams slow;
  slow.side = 0.4;
  slow.accel = 0.05;
  slow.section_time = 2.0;
  const SquareTask slow_task(slow, ArmParams{});
  CHECK(slow_task.lap_time() == 24.0);
  check_close(slow_task.cartesian(6.0).p, Vec2(0.2, 1.0), 0.0, 1e-15);

  for (double bad : {0.0, -0.1, std::nan(""), HUGE_VAL}) {
    SquareTaskParams q;
    q.section_time = bad;
    CAPTURE(bad);
    CHECK_THROWS_WITH(SquareTask(q, ArmParams{}), Contains("section_time"));
    q = SquareTaskParams{};
    q.side = bad;
    CHECK_THROWS_AS(SquareTask(q, ArmParams{}), std::invalid_argument);
  }
  const SquareTask task(SquareTaskParams{}, ArmParams{});
  CHECK_THROWS_AS(task.cartesian(-1.0), std::invalid_argument);
  CHECK_THROWS_AS(task.joint(std::nan("")), std::invalid_argument);
}

TEST_CASE("SquareTask rejects unreachable, off-branch and near-singular squares", "[task]") {
  SquareTaskParams far;
  far.center = Vec2(0.0, 3.0);
  CHECK_THROWS_AS(SquareTask(far, ArmParams{}), std::domain_error);
  CHECK_THROWS_WITH(SquareTask(far, ArmParams{}), Contains("out of reach"));

  // Just reachable except its top edge: corner (−0.1, 2.0) is √4.01 m > 2 m away.
  SquareTaskParams edge;
  edge.center = Vec2(0.0, 1.9);
  CHECK_THROWS_AS(SquareTask(edge, ArmParams{}), std::domain_error);

  SquareTaskParams below;
  below.center = Vec2(0.0, -1.2);
  CHECK_THROWS_AS(SquareTask(below, ArmParams{}), std::domain_error);
  CHECK_THROWS_WITH(SquareTask(below, ArmParams{}), Contains("branch"));

  // Corner 0 at the base, where the arm is folded (q2 = −π, sin q2 = 0).
  SquareTaskParams folded;
  folded.center = Vec2(0.1, 0.1);
  CHECK_THROWS_AS(SquareTask(folded, ArmParams{}), std::domain_error);
  CHECK_THROWS_WITH(SquareTask(folded, ArmParams{}), Contains("singular"));
}
