// CartesianPath: the base of every end-effector trajectory but the square (a PlaneTrajectory,
// plane_trajectory.hpp; no arm). It reduces t ≥ 0 to the time in the lap,
// tl = fmod(t, lap_time) (exact), and asks the trajectory for (p, ṗ, p̈) at tl. The two-link arm
// follows it through TwoLinkIkPath (path_ik.hpp), an arm from a description through
// CartesianJointReference (cartesian_joint_reference.hpp).
#pragma once

#include <functional>
#include <memory>

#include "fdcmac/task/lap_phase.hpp"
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

// The CartesianPath whose (p, ṗ, p̈) at tl is at_lap_time(tl): a kind that is a closed form of
// its parameters (circle, figure-eight, polygon) is its checks and this function.
std::unique_ptr<PlaneTrajectory> lap_trajectory(double lap_time, const char* who,
                                                std::function<CartesianReference(double tl)> at_lap_time);

// The lap_trajectory of a closed curve turned once per lap by the angle θ (circle, figure-eight):
// at_angle gives (p, ṗ, p̈) from θ, θ̇, θ̈ = lap_angle(tl, …) of params' period, timing, start
// angle and direction.
template <class AngleParams, class AtAngle>
std::unique_ptr<PlaneTrajectory> angle_trajectory(const AngleParams& params, const char* who, AtAngle at_angle) {
  return lap_trajectory(params.period, who, [params, at_angle](double tl) {
    return at_angle(lap_angle(tl, params.period, params.timing, params.start_angle, params.counter_clockwise));
  });
}

// t reduced to [0, lap_time): throws std::invalid_argument "<who>: time must be finite and >= 0".
double time_in_lap(double t, double lap_time, const char* who);
// Throws std::invalid_argument "<who>: <what> must be finite and > 0, got <value>" unless it is.
void require_positive(double value, const char* who, const char* what);

}  // namespace fdcmac
