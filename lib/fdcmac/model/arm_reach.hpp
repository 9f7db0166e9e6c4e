// The reach of a serial arm: a bound R on the distance from a fixed point of joint 1's axis to
// the tool, for every q within the joints' travel (issue 28 items 6 and 7: the default bound of
// a run's tracking error, experiment/tracking_failure.hpp). Through the ArmDynamics seam, at q = 0:
//   a revolute joint i's axis is the line of ω_i through a_i = p + ω_i × v_i (the Jacobian column
//   of a revolute joint is v_i = ω_i × (p − c) for any c on the axis, so ω_i × v_i = −(p − c)⊥);
//   any point f_i = a_i + t_i ω_i of it is fixed in links i−1 and i alike (a rotation leaves its
//   axis in place), so |f_{k+1} − f_k| between the points of two successive revolute joints (and
//   |p − f_last|) is the same at every q;
//   a prismatic joint i (a column without rotation) moves everything past it by q_i along its
//   axis: the segment across it grows by at most its travel s_i = max(|lower_i|, |upper_i|);
//   R(t) = Σ_k |f_{k+1} − f_k| + |p − f_last| + Σ_prismatic s_i,
// and by the triangle inequality |p(q) − f_1| ≤ R(t) for all q and any choice of the t_i. The
// tightest bound of this form, min over t of R(t), is a convex problem (a sum of norms of affine
// functions of t); it is solved by iteratively reweighted least squares from the points that
// follow the links (f_i the point of axis i nearest f_{i−1}, f_0 the base origin), and R is the
// least R(t) met, so every iterate is a valid bound and R never exceeds the start's.
// On a planar arm without offsets (the thesis's) R is the sum of the link lengths, L1 + L2; on
// the UR5 √((a2 + a3)² + d4²) + √(d5² + d6²) = 0.9499 m (straight from the shoulder to where the
// axes of joints 4 and 5 meet, then to the tool), where the points that follow the links gave
// 1.1925 m (about the sum of every length); the stretched arm reaches 0.9318 m.
// Cost: one tool pose, one Jacobian and up to 400 least-squares solves of n unknowns, none when
// every segment of the start is perpendicular to the axes at its ends (a planar arm): the start
// is then the least R (R's derivative in every t_k is 0, and R is convex).
#pragma once

#include <vector>

#include "fdcmac/model/arm_dynamics.hpp"

namespace fdcmac {

// R above, m. `travel`: per joint, the prismatic joints' travel s_i (m; revolute joints'
// entries are not read); empty, or +infinity for a prismatic joint: R = +infinity (a prismatic
// joint's travel is not bounded by the kinematics).
double arm_reach(const ArmDynamics& arm, const std::vector<double>& travel = {});

}  // namespace fdcmac
