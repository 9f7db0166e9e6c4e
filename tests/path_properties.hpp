// Test helper: the properties every Path (and plane trajectory on the two-link arm) must have, checked against independent values —
// ṗ and p̈ against central differences of p and ṗ, q̇d and q̈d against central differences of
// qd, FK(qd) = pd, and periodicity (t and t + k·lap give the same references).
#pragma once

#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "fdcmac/model/arm_kinematics.hpp"
#include "fdcmac/task/path.hpp"
#include "fdcmac/task/path_ik.hpp"
#include "fdcmac/task/plane_trajectory.hpp"

namespace fdcmac::test {

struct PathTolerances {
  double dp = 1e-8;    // m/s, ṗ vs FD of p
  double ddp = 1e-7;   // m/s², p̈ vs FD of ṗ
  double dq = 1e-8;    // rad/s
  double ddq = 1e-7;   // rad/s²
  double period = 1e-12;
};

// Checks at `times` (away from any point where p̈ jumps). h = 1e-6 s: for the paths tested
// (|p| ~ 1 m, speeds ≤ 0.2 m/s, lap ≥ 4 s), FD rounding ε|p|/h ≈ 2e-10 and truncation
// h²|p'''|/6 ≲ 1e-12, so ṗ is checked to 1e-8 (50× the rounding estimate) and p̈ (a
// difference of ṗ, whose own rounding is larger) to 1e-7; bounds from this error model, not
// calibrated per path.
// `joint(t)` is the joint reference the arm follows (a Path's joint(), or the two-link IK of a
// plane trajectory).
template <class JointAt>
void check_reference_properties(const PlaneTrajectory& path, JointAt joint_at, const ArmParams& arm,
                                const std::vector<double>& times, const PathTolerances& tol) {
  constexpr double h = 1e-6;
  for (double t : times) {
    CAPTURE(t);
    const CartesianReference c = path.cartesian(t);
    const CartesianReference cp = path.cartesian(t + h);
    const CartesianReference cm = path.cartesian(t - h);
    CHECK(((cp.p - cm.p) / (2 * h) - c.dp).cwiseAbs().maxCoeff() < tol.dp);
    CHECK(((cp.dp - cm.dp) / (2 * h) - c.ddp).cwiseAbs().maxCoeff() < tol.ddp);
    const JointReference j = joint_at(t);
    const JointReference jp = joint_at(t + h);
    const JointReference jm = joint_at(t - h);
    CHECK(((jp.q - jm.q) / (2 * h) - j.dq).cwiseAbs().maxCoeff() < tol.dq);
    CHECK(((jp.dq - jm.dq) / (2 * h) - j.ddq).cwiseAbs().maxCoeff() < tol.ddq);
    CHECK((forward_kinematics(arm, j.q) - c.p).cwiseAbs().maxCoeff() < 1e-14);
    for (int k : {1, 3, 20}) {
      CAPTURE(k);
      const CartesianReference ck = path.cartesian(t + k * path.lap_time());
      CHECK((ck.p - c.p).cwiseAbs().maxCoeff() < tol.period);
      CHECK((ck.dp - c.dp).cwiseAbs().maxCoeff() < tol.period * 10);
      CHECK((ck.ddp - c.ddp).cwiseAbs().maxCoeff() < tol.period * 100);
    }
  }
}

inline void check_path_properties(const Path& path, const ArmParams& arm, const std::vector<double>& times,
                                  const PathTolerances& tol = {}) {
  check_reference_properties(path, [&path](double t) { return path.joint(t); }, arm, times, tol);
}
// A plane trajectory on the two-link arm: its joint reference by the two-link IK (path_ik.hpp).
inline void check_path_properties(const PlaneTrajectory& trajectory, const ArmParams& arm, const std::vector<double>& times,
                                  const PathTolerances& tol = {}) {
  check_reference_properties(trajectory, [&](double t) { return joint_reference(arm, trajectory.cartesian(t)); }, arm, times, tol);
}

// Value, first and second derivatives continuous across the lap boundary (C² periodic):
// the references just before the lap end and just after the start differ by O(δ).
inline void check_c2_across_lap(const PlaneTrajectory& path, double bound = 1e-8) {
  const double delta = 1e-9;
  const CartesianReference before = path.cartesian(path.lap_time() - delta);
  const CartesianReference after = path.cartesian(path.lap_time() + delta);
  CHECK((after.p - before.p).norm() < bound);
  CHECK((after.dp - before.dp).norm() < bound);
  CHECK((after.ddp - before.ddp).norm() < bound * 100);
}

// n times spread over (0, lap), offset so none falls on a knot at a simple fraction of the lap.
inline std::vector<double> spread_times(double lap, int n) {
  std::vector<double> t;
  for (int i = 0; i < n; ++i) t.push_back(lap * (i + 0.37) / n);
  return t;
}

}  // namespace fdcmac::test
