// Arm kinematics: FK, J, J̇ and the branch-restricted IK of the two-link arm (SPEC §1, §2).
#include "fdcmac/model/arm_kinematics.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace fdcmac {

Vec2 forward_kinematics(const ArmParams& arm, const Vec2& q) {
  const double q12 = q(0) + q(1);
  return Vec2(arm.l1 * std::cos(q(0)) + arm.l2 * std::cos(q12),
              arm.l1 * std::sin(q(0)) + arm.l2 * std::sin(q12));
}

ArmAngles arm_angles(const Vec2& q) {
  const double q12 = q(0) + q(1);
  return ArmAngles{std::sin(q(0)), std::cos(q(0)), std::sin(q12), std::cos(q12)};
}

Mat2 jacobian(const ArmParams& arm, const ArmAngles& t) {
  const double a = arm.l2 * t.s12;
  const double b = arm.l2 * t.c12;
  Mat2 j;
  j << -arm.l1 * t.s1 - a, -a,
      arm.l1 * t.c1 + b, b;
  return j;
}

Mat2 jacobian(const ArmParams& arm, const Vec2& q) { return jacobian(arm, arm_angles(q)); }

Mat2 jacobian_dot(const ArmParams& arm, const ArmAngles& t, const Vec2& dq) {
  const double w12 = dq(0) + dq(1);  // angular rate of link 2 in the base frame
  const double a = arm.l2 * t.c12 * w12;
  const double b = arm.l2 * t.s12 * w12;
  Mat2 jd;
  jd << -arm.l1 * t.c1 * dq(0) - a, -a,
      -arm.l1 * t.s1 * dq(0) - b, -b;
  return jd;
}

Mat2 jacobian_dot(const ArmParams& arm, const Vec2& q, const Vec2& dq) { return jacobian_dot(arm, arm_angles(q), dq); }

Vec2 inverse_kinematics(const ArmParams& arm, const Vec2& p) {
  const double x = p(0);
  const double y = p(1);
  const double d = (x * x + y * y - arm.l1 * arm.l1 - arm.l2 * arm.l2) / (2.0 * arm.l1 * arm.l2);
  // Written as !(|D| <= 1) so that a NaN point is reported too rather than propagated.
  if (!(std::abs(d) <= 1.0)) {
    throw std::domain_error(fmt::format(
        "inverse_kinematics: point ({}, {}) is out of reach of the arm (L1 = {}, L2 = {}): "
        "cos q2 would be {}, outside [-1, 1]",
        x, y, arm.l1, arm.l2, d));
  }
  const double q2 = -std::acos(d);  // elbow branch q2 ∈ [−π, 0] (SPEC §2)
  double q1 = std::atan2(y, x) - std::atan2(arm.l2 * std::sin(q2), arm.l1 + arm.l2 * std::cos(q2));
  // Each atan2 lies in [−π, π], so one wrap brings the difference into (−π, π].
  if (q1 > kPi) {
    q1 -= 2.0 * kPi;
  } else if (q1 <= -kPi) {
    q1 += 2.0 * kPi;
  }
  if (!(q1 >= 0.0 && q1 <= kPi)) {
    throw std::domain_error(fmt::format(
        "inverse_kinematics: point ({}, {}) needs q1 = {} rad (q2 = {} rad), outside the "
        "configured branch q1 in [0, pi], q2 in [-pi, 0]",
        x, y, q1, q2));
  }
  return Vec2(q1, q2);
}

}  // namespace fdcmac
