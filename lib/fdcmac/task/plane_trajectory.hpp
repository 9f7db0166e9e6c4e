// PlaneTrajectory: a periodic end-effector trajectory in a plane, without an arm — one lap every
// lap_time() seconds, and at any t ≥ 0 the point, velocity and acceleration (p, ṗ, p̈), exact and
// analytic. It is what every Cartesian path is (cartesian_path.hpp: circle, figure-eight, polygon,
// waypoints, file, random). An arm turns it into a joint reference with its own inverse
// kinematics: the two-link arm by the closed-form IK of path_ik.hpp (TwoLinkIkPath, a Path), an
// arm from a description placed in its workspace (cartesian_joint_reference.hpp).
#pragma once

#include <vector>

#include "fdcmac/model/types.hpp"

namespace fdcmac {

struct CartesianReference {
  Vec2 p, dp, ddp;  // m, m/s, m/s²
};

class PlaneTrajectory {
 public:
  virtual ~PlaneTrajectory() = default;
  virtual double lap_time() const = 0;  // s, > 0
  // The reference at time t ≥ 0 (periodic over laps). Throws std::invalid_argument if t is
  // negative or not finite.
  virtual CartesianReference cartesian(double t) const = 0;
  // The times in [0, lap_time) where the trajectory's pieces start (a waypoint, a file's sample),
  // for the load-time check to sample every piece whatever its length (path_check.hpp); empty
  // for a trajectory of one smooth piece.
  virtual std::vector<double> segment_starts() const { return {}; }
};

}  // namespace fdcmac
