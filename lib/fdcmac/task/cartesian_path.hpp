// CartesianPath: the base of every end-effector trajectory but the square (a PlaneTrajectory,
// plane_trajectory.hpp; no arm). It reduces t ≥ 0 to the time in the lap,
// tl = fmod(t, lap_time) (exact), and asks the trajectory for (p, ṗ, p̈) at tl. The two-link arm
// follows it through TwoLinkIkPath (path_ik.hpp), an arm from a description through
// CartesianJointReference (cartesian_joint_reference.hpp).
#pragma once

#include "fdcmac/task/plane_trajectory.hpp"

namespace fdcmac {

class CartesianPath : public PlaneTrajectory {
 public:
  // Throws std::invalid_argument if lap_time is not finite and > 0 (`who` names the path).
  CartesianPath(double lap_time, const char* who);

  double lap_time() const override { return lap_time_; }
  CartesianReference cartesian(double t) const override;

 protected:
  // (p, ṗ, p̈) at tl ∈ [0, lap_time).
  virtual CartesianReference at_lap_time(double tl) const = 0;

 private:
  double lap_time_;
  const char* who_;
};

// t reduced to [0, lap_time): throws std::invalid_argument "<who>: time must be finite and >= 0".
double time_in_lap(double t, double lap_time, const char* who);

}  // namespace fdcmac
