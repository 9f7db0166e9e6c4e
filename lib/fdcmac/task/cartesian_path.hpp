// CartesianPath: the base of every end-effector path but the square. It reduces t ≥ 0 to the
// time in the lap, tl = fmod(t, lap_time) (exact), asks the path for (p, ṗ, p̈) at tl, and gets
// the joint reference from the shared IK step (path_ik.hpp). Each path is checked once at load
// by check_path (path_check.hpp), so joint() does not throw on a loaded path.
#pragma once

#include "fdcmac/model/arm.hpp"
#include "fdcmac/task/path.hpp"

namespace fdcmac {

class CartesianPath : public Path {
 public:
  // Throws std::invalid_argument if lap_time is not finite and > 0 (`who` names the path).
  CartesianPath(const ArmParams& arm, double lap_time, const char* who);

  double lap_time() const override { return lap_time_; }
  CartesianReference cartesian(double t) const override;
  JointReference joint(double t) const override;

 protected:
  // (p, ṗ, p̈) at tl ∈ [0, lap_time).
  virtual CartesianReference at_lap_time(double tl) const = 0;
  const ArmParams& arm() const { return arm_; }

 private:
  ArmParams arm_;
  double lap_time_;
  const char* who_;
};

// t reduced to [0, lap_time): throws std::invalid_argument "<who>: time must be finite and >= 0".
double time_in_lap(double t, double lap_time, const char* who);

}  // namespace fdcmac
