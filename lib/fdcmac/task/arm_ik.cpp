// Inverse kinematics of an n-joint arm (lib/fdcmac/task/arm_ik.hpp).
#include "fdcmac/task/arm_ik.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/LU>
#include <fmt/format.h>

#include "fdcmac/model/types.hpp"

namespace fdcmac {
namespace {

// Geometry checks are exact up to rounding: KDL's FK of a planar chain with offsets of order
// 1 m lands within ~1e-15 of the closed form; 1e-12 leaves room for arms of a few metres.
constexpr double kGeometryTolerance = 1e-12;

Eigen::Vector2d unit(double angle) { return Eigen::Vector2d(std::cos(angle), std::sin(angle)); }

}  // namespace

Eigen::Matrix3d rpy_rotation(const Eigen::Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy(2), Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(rpy(1), Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy(0), Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

std::optional<PlanarArm> PlanarArm::from(const ArmDynamics& arm, std::string& why) {
  const int n = arm.joints();
  if (n != 2 && n != 3) {
    why = fmt::format("the analytic IK is for planar arms of 2 or 3 joints, this one has {}", n);
    return std::nullopt;
  }
  PlanarArm a;
  a.n_ = n;
  const VecX zero = VecX::Zero(n);
  const Eigen::Isometry3d pose0 = arm.tool_pose(zero);
  const MatX J0 = arm.jacobian(zero);
  const Eigen::Vector3d p0 = pose0.translation();
  a.z0_ = p0(2);
  a.psi0_ = std::atan2(pose0.linear()(1, 0), pose0.linear()(0, 0));
  Eigen::Vector2d c[4];
  for (int i = 0; i < n; ++i) c[i] = Eigen::Vector2d(p0(0) - J0(1, i), p0(1) + J0(0, i));  // v = ẑ × (p − c_i)
  c[n] = p0.head<2>();
  a.c1_ = c[0];
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d link = c[i + 1] - c[i];
    a.l_[i] = link.norm();
    a.alpha_[i] = std::atan2(link(1), link(0));
    if (!(a.l_[i] > kGeometryTolerance)) {
      why = fmt::format("link {} has no length in the arm's plane (joint {} sits on the next one)", i + 1, i + 1);
      return std::nullopt;
    }
  }
  // The closed form must reproduce the model: axes along +z, no motion out of the plane.
  const double probes[3][3] = {{0.0, 0.0, 0.0}, {0.3, -0.7, 1.1}, {-1.2, 2.0, -0.4}};
  for (const auto& probe : probes) {
    VecX q(n);
    for (int i = 0; i < n; ++i) q(i) = probe[i];
    const Eigen::Isometry3d pose = arm.tool_pose(q);
    const MatX J = arm.jacobian(q);
    for (int i = 0; i < n; ++i) {
      if (std::abs(J(2, i)) > kGeometryTolerance || std::abs(J(3, i)) > kGeometryTolerance ||
          std::abs(J(4, i)) > kGeometryTolerance || std::abs(J(5, i) - 1.0) > kGeometryTolerance) {
        why = fmt::format("joint {} is not a revolute joint about the base's +z (Jacobian column vz, wx, wy, wz = {}, {}, {}, {})",
                          i + 1, J(2, i), J(3, i), J(4, i), J(5, i));
        return std::nullopt;
      }
    }
    const double dyaw = std::remainder(std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)) - a.tool_yaw(q), 2.0 * kPi);
    if ((pose.translation().head<2>() - a.position(q)).norm() > kGeometryTolerance ||
        std::abs(pose.translation()(2) - a.z0_) > kGeometryTolerance || std::abs(dyaw) > kGeometryTolerance) {
      why = "its forward kinematics is not that of a planar chain of revolute joints";
      return std::nullopt;
    }
  }
  return a;
}

Eigen::Vector2d PlanarArm::position(const Eigen::VectorXd& q) const {
  Eigen::Vector2d p = c1_;
  double theta = 0.0;
  for (int i = 0; i < n_; ++i) {
    theta += q(i);
    p += l_[i] * unit(theta + alpha_[i]);
  }
  return p;
}

double PlanarArm::tool_yaw(const Eigen::VectorXd& q) const { return psi0_ + q.sum(); }

Eigen::VectorXd PlanarArm::solve(const Eigen::Vector2d& p, double yaw, bool elbow_positive) const {
  Eigen::Vector2d w = p;
  const double theta3 = yaw - psi0_;
  if (n_ == 3) w -= l_[2] * unit(theta3 + alpha_[2]);
  const Eigen::Vector2d d = w - c1_;
  const double l1 = l_[0], l2 = l_[1];
  const double cos_gamma = (d.squaredNorm() - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  if (!(std::abs(cos_gamma) <= 1.0)) {  // also a NaN point
    throw std::domain_error(fmt::format("out of reach: the {} ({}, {}) m is {} m from joint 1, links 1 and 2 reach [{}, {}] m",
                                        n_ == 3 ? "wrist point" : "point", w(0), w(1), d.norm(), std::abs(l1 - l2), l1 + l2));
  }
  const double gamma = elbow_positive ? std::acos(cos_gamma) : -std::acos(cos_gamma);
  const double beta1 = std::atan2(d(1), d(0)) - std::atan2(l2 * std::sin(gamma), l1 + l2 * std::cos(gamma));
  VecX q(n_);
  q(0) = beta1 - alpha_[0];
  q(1) = gamma + alpha_[0] - alpha_[1];
  if (n_ == 3) q(2) = theta3 - q(0) - q(1);
  return q;
}

Eigen::Matrix<double, 6, 1> pose_error(const ArmDynamics& arm, const Eigen::VectorXd& q, const Eigen::Vector3d& p,
                                       const Eigen::Matrix3d& R) {
  const Eigen::Isometry3d pose = arm.tool_pose(q);
  const Eigen::AngleAxisd turn(R * pose.linear().transpose());  // via a quaternion: accurate at small angles
  Eigen::Matrix<double, 6, 1> e;
  e.head<3>() = p - pose.translation();
  e.tail<3>() = turn.angle() * turn.axis();
  return e;
}

namespace {

// The damped-least-squares loop of solve_pose, on a Jacobian of type Jac (6×6 fixed for six
// joints, whose algebra the stored results were computed with; 6×n dynamic beyond) and a step of
// type Step.
template <class Jac, class Step>
PoseSolve damped_least_squares(const ArmDynamics& arm, const Eigen::Vector3d& p, const Eigen::Matrix3d& R,
                               const Eigen::VectorXd& start, double tolerance, int max_iterations) {
  constexpr double kLambda2 = 1e-6;  // λ = 1e-3
  constexpr double kMaxStep = 0.5;   // rad per iteration, max-norm
  PoseSolve s;
  s.q = start;
  for (;; ++s.iterations) {
    const Eigen::Matrix<double, 6, 1> e = pose_error(arm, s.q, p, R);
    s.position_error = e.head<3>().norm();
    s.orientation_error = e.tail<3>().norm();
    s.converged = s.position_error <= tolerance && s.orientation_error <= tolerance;
    if (s.converged || s.iterations == max_iterations || !e.allFinite()) return s;
    const Jac J = arm.jacobian(s.q);
    const Eigen::Matrix<double, 6, 6> A = J * J.transpose() + kLambda2 * Eigen::Matrix<double, 6, 6>::Identity();
    Step dq = J.transpose() * A.partialPivLu().solve(e);
    const double largest = dq.cwiseAbs().maxCoeff();
    if (largest > kMaxStep) dq *= kMaxStep / largest;
    s.q += dq;
  }
}

}  // namespace

PoseSolve solve_pose(const ArmDynamics& arm, const Eigen::Vector3d& p, const Eigen::Matrix3d& R, const Eigen::VectorXd& start,
                     double tolerance, int max_iterations) {
  if (arm.joints() < 6) throw std::invalid_argument(fmt::format("solve_pose: expected an arm of 6 joints or more, got {}", arm.joints()));
  if (start.size() != arm.joints()) throw std::invalid_argument("solve_pose: start has not one angle per joint");
  // Redundant arms: the same step with a 6×n Jacobian is the minimum-norm correction (the
  // solution nearest `start` to first order).
  if (arm.joints() > 6) return damped_least_squares<MatX, VecX>(arm, p, R, start, tolerance, max_iterations);
  return damped_least_squares<Eigen::Matrix<double, 6, 6>, Eigen::Matrix<double, 6, 1>>(arm, p, R, start, tolerance, max_iterations);
}

}  // namespace fdcmac
