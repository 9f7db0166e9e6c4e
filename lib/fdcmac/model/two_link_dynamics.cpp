// TwoLinkDynamics: the two-link closed form as an ArmDynamics (see the header for the frames).
#include "fdcmac/model/two_link_dynamics.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/model/arm_kinematics.hpp"

namespace fdcmac {

namespace {

Vec2 joint_vector(const Eigen::Ref<const VecX>& v, const char* what) {
  if (v.size() != 2) {
    throw std::invalid_argument(
        fmt::format("TwoLinkDynamics: {} has {} entries, the two-link arm has 2 joints", what, v.size()));
  }
  return Vec2(v(0), v(1));
}

}  // namespace

TwoLinkDynamics::TwoLinkDynamics(const ArmParams& params) : arm_(params) {}

MatX TwoLinkDynamics::mass_matrix(const VecX& q) const {
  return arm_.mass_matrix(joint_vector(q, "q"));
}

VecX TwoLinkDynamics::coriolis_centrifugal(const VecX& q, const VecX& dq) const {
  return arm_.coriolis_vector(joint_vector(q, "q"), joint_vector(dq, "dq"));
}

VecX TwoLinkDynamics::gravity(const VecX& q) const {
  return arm_.gravity_vector(joint_vector(q, "q"));
}

VecX TwoLinkDynamics::bias(const VecX& q, const VecX& dq) const {
  return arm_.bias_vector(joint_vector(q, "q"), joint_vector(dq, "dq"));
}

void TwoLinkDynamics::mass_matrix_into(const Eigen::Ref<const VecX>& q, Eigen::Ref<MatX> m) const {
  m = arm_.mass_matrix(joint_vector(q, "q"));
}

void TwoLinkDynamics::bias_into(const Eigen::Ref<const VecX>& q, const Eigen::Ref<const VecX>& dq, Eigen::Ref<VecX> out) const {
  out = arm_.bias_vector(joint_vector(q, "q"), joint_vector(dq, "dq"));
}

VecX TwoLinkDynamics::inverse_dynamics(const VecX& q, const VecX& dq, const VecX& a) const {
  return arm_.inverse_dynamics(joint_vector(q, "q"), joint_vector(dq, "dq"), joint_vector(a, "a"));
}

void TwoLinkDynamics::inverse_mass_matrix_into(const Eigen::Ref<const VecX>& q, Eigen::Ref<MatX> out) const {
  out = arm_.inverse_mass_matrix(joint_vector(q, "q"));
}

Eigen::Isometry3d TwoLinkDynamics::tool_pose(const VecX& q) const {
  const Vec2 q2 = joint_vector(q, "q");
  const Vec2 p = forward_kinematics(arm_.params(), q2);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(q2(0) + q2(1), Eigen::Vector3d::UnitZ()).toRotationMatrix();
  pose.translation() = Eigen::Vector3d(p(0), p(1), 0.0);
  return pose;
}

MatX TwoLinkDynamics::jacobian(const VecX& q) const {
  MatX j = MatX::Zero(6, 2);
  j.topRows<2>() = fdcmac::jacobian(arm_.params(), joint_vector(q, "q"));
  j.row(5).setOnes();  // ωz = q̇1 + q̇2
  return j;
}

VecX TwoLinkDynamics::jacobian_dot_times_dq(const VecX& q, const VecX& dq) const {
  const Vec2 v = joint_vector(dq, "dq");
  VecX a = VecX::Zero(6);
  a.head<2>() = jacobian_dot(arm_.params(), joint_vector(q, "q"), v) * v;
  return a;
}

std::unique_ptr<ArmDynamics> TwoLinkDynamics::with_payload(double kg) const {
  if (!std::isfinite(kg) || kg < 0.0) {
    throw std::invalid_argument(fmt::format("TwoLinkDynamics: payload must be finite and >= 0 kg, got {}", kg));
  }
  ArmParams p = arm_.params();
  p.m2 += kg;
  return std::make_unique<TwoLinkDynamics>(p);
}

}  // namespace fdcmac
