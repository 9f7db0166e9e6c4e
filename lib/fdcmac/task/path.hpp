// Path: the seam between a reference trajectory and the simulator. A path is periodic — one
// lap (one iteration) every lap_time() seconds — and gives, at any t ≥ 0, the end-effector
// reference (p, ṗ, p̈) and the joint reference (qd, q̇d, q̈d), both exact and analytic.
// A Cartesian path (cartesian_path.hpp: circle, figure-eight, polygon, waypoints, file) gets
// its joint reference from the IK step of path_ik.hpp; a joint-space path (joint_sinusoids) its
// Cartesian one from forward kinematics. The square of the thesis (square_task.hpp) implements
// it with its own arithmetic, unchanged. check_path (path_check.hpp) is the one load-time check.
#pragma once

#include <vector>

#include "fdcmac/model/types.hpp"
#include "fdcmac/task/joint_reference.hpp"

namespace fdcmac {

struct CartesianReference {
  Vec2 p, dp, ddp;  // m, m/s, m/s²
};

class Path {
 public:
  virtual ~Path() = default;
  virtual double lap_time() const = 0;  // s, > 0
  // References at time t ≥ 0 (periodic over laps). Throw std::invalid_argument if t is negative
  // or not finite; a path checked at load never throws otherwise.
  virtual CartesianReference cartesian(double t) const = 0;
  virtual JointReference joint(double t) const = 0;
  // The times in [0, lap_time) where the path's pieces start (a waypoint, a file's sample), for
  // the load-time check to sample every piece whatever its length (path_check.hpp); empty for a
  // path of one smooth piece.
  virtual std::vector<double> segment_starts() const { return {}; }
};

}  // namespace fdcmac
