// The reach of a serial arm of revolute joints: a bound R on the distance from a fixed point of
// joint 1's axis to the tool, for every q (issue 28 item 6: the default bound of a run's tracking
// error, experiment/tracking_failure.hpp). Through the ArmDynamics seam, at q = 0:
//   joint i's axis is the line of ω_i through a_i = p + ω_i × v_i (the Jacobian column of a
//   revolute joint is v_i = ω_i × (p − c) for any c on the axis, so ω_i × v_i = −(p − c)⊥);
//   f_i is the point of that line nearest f_{i−1} (f_0: the base origin), so the points follow
//   the links (the points nearest the tool would not, on axes along the arm: a loose bound);
//   R = Σ_{i<n} |f_{i+1} − f_i| + |p − f_n|.
// Any point of axis i is fixed in links i−1 and i alike (a rotation leaves its axis in place), so
// f_i and f_{i+1} are two points of link i and |f_{i+1} − f_i| is the same at every q; by the
// triangle inequality |p(q) − f_1| ≤ R for all q. On a planar arm without offsets (the thesis's)
// R is the sum of the link lengths, L1 + L2.
// Cost: one tool pose and one Jacobian.
#pragma once

#include "fdcmac/model/arm_dynamics.hpp"

namespace fdcmac {

// R above, m. Returns +infinity when a joint is not revolute (a Jacobian column without rotation:
// a prismatic joint's travel is not bounded by the kinematics).
double arm_reach(const ArmDynamics& arm);

}  // namespace fdcmac
