// Path: the seam between a reference and the two-link simulator. A path is a plane trajectory
// (plane_trajectory.hpp: periodic, one lap every lap_time() seconds, the end-effector reference
// (p, ṗ, p̈) at any t ≥ 0) that also gives the two-link arm's joint reference (qd, q̇d, q̈d), exact
// and analytic. A Cartesian path gets its joint reference from the two-link IK (IkPath,
// path_ik.hpp: the square of the thesis, square_task.hpp, with its own arithmetic, and any plane
// trajectory through TwoLinkIkPath); a joint-space path (joint_sinusoids) its Cartesian one from
// forward kinematics. check_path (path_check.hpp) is the one load-time check.
#pragma once

#include "fdcmac/model/types.hpp"
#include "fdcmac/task/joint_reference.hpp"
#include "fdcmac/task/plane_trajectory.hpp"

namespace fdcmac {

class Path : public PlaneTrajectory {
 public:
  // The joint reference at time t ≥ 0 (periodic over laps). Throws std::invalid_argument if t
  // is negative or not finite; a path checked at load never throws otherwise.
  virtual JointReference joint(double t) const = 0;
  // joint(t) and cartesian(t).p together, the same values (the lap's table, sim/lap_reference.hpp):
  // the one a path derives from the other is computed once.
  virtual void joint_and_point(double t, JointReference& joint, Vec2& point) const = 0;
};

}  // namespace fdcmac
