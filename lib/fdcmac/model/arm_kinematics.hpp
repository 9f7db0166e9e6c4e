// Arm kinematics: forward and inverse kinematics of the two-link planar arm, its Jacobian and
// the Jacobian's time derivative (SPEC §1, §2; thesis ch. 4.2 "using inverse kinematics").
//
//   p = [L1 c1 + L2 c12,  L1 s1 + L2 s12]                       (SPEC §1)
//   ṗ = J(q) q̇,   p̈ = J(q) q̈ + J̇(q, q̇) q̇
//
// Only ArmParams::l1 and l2 are used. All functions are pure.
#pragma once

#include <cmath>

#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/fast_sincos.hpp"
#include "fdcmac/model/types.hpp"

namespace fdcmac {

// End-effector position p(q).
Vec2 forward_kinematics(const ArmParams& arm, const Vec2& q);
// The same from sin q2 and cos q2 (t2) by the angle-sum identities c12 = c1 c2 − s1 s2,
// s12 = s1 c2 + c1 s2: one sincos (of q1, by fast_sincos) instead of two. The plant's tool position, where the
// step's cos q2 and sin q2 are already remembered (trig_memo.hpp); equal to the form above
// within a few units in the last place. Inline: the recorder's tool position every plant step.
inline Vec2 forward_kinematics(const ArmParams& arm, const Vec2& q, const SinCos& t2) {
  const SinCos t1 = fast_sincos(q(0));
  const double s1 = t1.sin, c1 = t1.cos;
  const double c12 = c1 * t2.cos - s1 * t2.sin;
  const double s12 = s1 * t2.cos + c1 * t2.sin;
  return Vec2(arm.l1 * c1 + arm.l2 * c12, arm.l1 * s1 + arm.l2 * s12);
}

// J(q) = ∂p/∂q.  det J = L1 L2 sin q2: singular when the arm is stretched or folded.
Mat2 jacobian(const ArmParams& arm, const Vec2& q);

// J̇(q, q̇) = d/dt J(q(t)).
Mat2 jacobian_dot(const ArmParams& arm, const Vec2& q, const Vec2& dq);

// sin and cos of q1 and of q1 + q2 (std::sin, std::cos), and J, J̇ from them: the forms above
// are these, so J and J̇ at one q (the IK step of a path, task/path_ik.cpp) can share one
// evaluation of the four (the same values, bit for bit).
struct ArmAngles {
  double s1, c1, s12, c12;
};
ArmAngles arm_angles(const Vec2& q);
Mat2 jacobian(const ArmParams& arm, const ArmAngles& t);
Mat2 jacobian_dot(const ArmParams& arm, const ArmAngles& t, const Vec2& dq);

// Joint angles reaching p on the branch of SPEC §2 (q1 ∈ [0, π], q2 ∈ [−π, 0]):
//   D  = (x² + y² − L1² − L2²) / (2 L1 L2),   q2 = −acos D
//   q1 = atan2(y, x) − atan2(L2 sin q2, L1 + L2 cos q2), wrapped into (−π, π]
// Throws std::domain_error naming the point if |D| > 1 (out of reach) or if q1 ∉ [0, π]
// (reachable only on another branch). No tolerance on either test.
Vec2 inverse_kinematics(const ArmParams& arm, const Vec2& p);

}  // namespace fdcmac
