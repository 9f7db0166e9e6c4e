// The two-link arm's IK step from an end-effector reference to the joint reference (SPEC §2):
//   qd = IK(pd)  (branch q1 ∈ [0, π], q2 ∈ [−π, 0]),  q̇d = J⁻¹ ṗd,  q̈d = J⁻¹ (p̈d − J̇ q̇d)
// and TwoLinkIkPath, a plane trajectory (plane_trajectory.hpp) followed by the two-link arm
// through it: the Path every Cartesian kind becomes on the two-link arm.
#pragma once

#include <memory>
#include <vector>

#include "fdcmac/model/arm.hpp"
#include "fdcmac/task/path.hpp"
#include "fdcmac/task/plane_trajectory.hpp"

namespace fdcmac {

// Throws std::domain_error (from inverse_kinematics) if p is unreachable; J must be invertible
// (|sin q2| > 0), which check_path guarantees along a loaded path.
JointReference joint_reference(const ArmParams& arm, const CartesianReference& c);

class TwoLinkIkPath final : public Path {
 public:
  // Throws std::invalid_argument for invalid link lengths (Arm) or a null trajectory.
  TwoLinkIkPath(std::unique_ptr<const PlaneTrajectory> trajectory, const ArmParams& arm);

  double lap_time() const override { return trajectory_->lap_time(); }
  CartesianReference cartesian(double t) const override { return trajectory_->cartesian(t); }
  JointReference joint(double t) const override { return joint_reference(arm_, trajectory_->cartesian(t)); }
  void joint_and_point(double t, JointReference& joint, Vec2& point) const override {
    const CartesianReference c = trajectory_->cartesian(t);
    joint = joint_reference(arm_, c);
    point = c.p;
  }
  std::vector<double> segment_starts() const override { return trajectory_->segment_starts(); }
  const PlaneTrajectory& trajectory() const { return *trajectory_; }

 private:
  std::unique_ptr<const PlaneTrajectory> trajectory_;
  ArmParams arm_;
};

}  // namespace fdcmac
