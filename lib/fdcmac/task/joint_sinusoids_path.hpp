// Joint sinusoids: a joint-space reference, each joint a sum of sinusoids (sinusoid_sum.hpp),
// the classic persistently exciting signal of adaptive control. The lap is `period`, which
// every term's frequency must divide (f·T a whole number), so the reference is periodic. One
// schema for every arm: one entry per joint (two on the two-link arm, n on an arm from a
// description).
// On the two-link arm it is a Path (make_joint_sinusoids_path), its end-effector reference from
// forward kinematics (SPEC §1):
//   p = FK(q),  ṗ = J q̇,  p̈ = J q̈ + J̇ q̇
// on an arm from a description a JointTask of the same sums (joint_sinusoids_task), whose tool
// reference the simulator takes as FK(qd) on the arm.
#pragma once

#include <memory>
#include <vector>

#include "fdcmac/model/arm.hpp"
#include "fdcmac/task/joint_task.hpp"
#include "fdcmac/task/path.hpp"
#include "fdcmac/task/sinusoid_sum.hpp"

namespace fdcmac {

struct JointSinusoidsParams {
  std::vector<SinusoidSum> joints{SinusoidSum{}, SinusoidSum{}};  // rad, one per joint; offsets default to 0
  double period = 12.0;                                            // s
};

// Throws std::invalid_argument if there is no joint, the period is not finite and > 0, a term
// is not finite, has a negative frequency, or a frequency whose f·T is not whole (to 1e-9).
void check_joint_sinusoids(const JointSinusoidsParams& params);

// Throws as check_joint_sinusoids, and std::invalid_argument unless there are two joints or for
// invalid link lengths (Arm).
std::unique_ptr<Path> make_joint_sinusoids_path(const JointSinusoidsParams& params, const ArmParams& arm);

// The reference of an arm of params.joints.size() joints: q_j(t) = the j-th sum at t. Throws as
// check_joint_sinusoids.
JointTask joint_sinusoids_task(const JointSinusoidsParams& params);

}  // namespace fdcmac
