// IkPath: a Path whose Cartesian reference is the primary one, its joint reference the two-link
// arm's IK step (SPEC §2):
//   qd = IK(pd)  (branch q1 ∈ [0, π], q2 ∈ [−π, 0]),  q̇d = J⁻¹ ṗd,  q̈d = J⁻¹ (p̈d − J̇ q̇d)
// written here once for the square (square_task.hpp) and TwoLinkIkPath, a plane trajectory
// (plane_trajectory.hpp) followed by the two-link arm through it: the Path every other Cartesian
// kind becomes on the two-link arm.
#pragma once

#include <memory>
#include <vector>

#include "fdcmac/model/arm.hpp"
#include "fdcmac/task/path.hpp"
#include "fdcmac/task/plane_trajectory.hpp"

namespace fdcmac {

// The IK step of c. Throws std::domain_error (from inverse_kinematics) if c.p is unreachable; J
// must be invertible (|sin q2| > 0), which the square's and check_path's load-time checks guarantee.
JointReference joint_reference(const ArmParams& arm, const CartesianReference& c);

class IkPath : public Path {
 public:
  // joint_reference of cartesian(t); joint_and_point also its point.
  JointReference joint(double t) const final;
  void joint_and_point(double t, JointReference& joint, Vec2& point) const final;

 protected:
  // Throws std::invalid_argument for invalid link lengths (Arm).
  explicit IkPath(const ArmParams& arm);
  ArmParams arm_;
};

class TwoLinkIkPath final : public IkPath {
 public:
  // Throws std::invalid_argument for invalid link lengths (Arm) or a null trajectory.
  TwoLinkIkPath(std::unique_ptr<const PlaneTrajectory> trajectory, const ArmParams& arm);

  double lap_time() const override { return trajectory_->lap_time(); }
  CartesianReference cartesian(double t) const override { return trajectory_->cartesian(t); }
  std::vector<double> segment_starts() const override { return trajectory_->segment_starts(); }

 private:
  std::unique_ptr<const PlaneTrajectory> trajectory_;
};

}  // namespace fdcmac
