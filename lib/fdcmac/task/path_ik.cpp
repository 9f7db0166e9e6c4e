// IkPath and TwoLinkIkPath (lib/fdcmac/task/path_ik.hpp).
#include "fdcmac/task/path_ik.hpp"

#include <stdexcept>
#include <utility>

#include <Eigen/LU>

#include "fdcmac/model/arm_kinematics.hpp"

namespace fdcmac {

JointReference joint_reference(const ArmParams& arm, const CartesianReference& c) {
  JointReference r;
  r.q = inverse_kinematics(arm, c.p);
  // Eigen's fixed 2×2 inverse is the closed-form adjugate / det.
  const ArmAngles t = arm_angles(r.q);  // J's and J̇'s sines and cosines, evaluated once
  const Mat2 j_inv = jacobian(arm, t).inverse();
  r.dq = j_inv * c.dp;                                          // SPEC §2
  r.ddq = j_inv * (c.ddp - jacobian_dot(arm, t, r.dq) * r.dq);  // SPEC §2
  return r;
}

JointReference IkPath::joint(double t) const { return joint_reference(arm_, cartesian(t)); }

void IkPath::joint_and_point(double t, JointReference& joint, Vec2& point) const {
  const CartesianReference c = cartesian(t);
  joint = joint_reference(arm_, c);
  point = c.p;
}

IkPath::IkPath(const ArmParams& arm) : arm_(arm) {
  Arm{arm};  // validates the link lengths (throws std::invalid_argument naming the field)
}

TwoLinkIkPath::TwoLinkIkPath(std::unique_ptr<const PlaneTrajectory> trajectory, const ArmParams& arm)
    : IkPath(arm), trajectory_(std::move(trajectory)) {
  if (!trajectory_) throw std::invalid_argument("TwoLinkIkPath: no trajectory");
}

}  // namespace fdcmac
