// CartesianJointReference (lib/fdcmac/task/cartesian_joint_reference.hpp).
#include "fdcmac/task/cartesian_joint_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/LU>
#include <Eigen/Eigenvalues>
#include <fmt/format.h>

#include "fdcmac/model/types.hpp"
#include "fdcmac/task/cartesian_path.hpp"

namespace fdcmac {
namespace {

constexpr const char* kWho = "CartesianJointReference";
constexpr std::int64_t kMaxSamples = std::int64_t{1} << 17;  // as sim/lap_reference: 2^17 per lap
// A time within this many sample steps of a sample is that sample (t = k·dt has rounding only).
constexpr double kOnSample = 1e-12;
// The lap closes when the joint angles after one lap are the first sample's to this (rad): far
// above the IK tolerance's effect on q (tol/σ_min ≤ 1e-10/0.01), far below a branch change (≥ 0.1).
constexpr double kClosure = 1e-6;

// x − 2πk, the k that brings it nearest `near`.
double nearest_turn(double x, double near) { return x - 2.0 * kPi * std::round((x - near) / (2.0 * kPi)); }

}  // namespace

CartesianJointReference::CartesianJointReference(const ArmDynamics& arm, std::unique_ptr<Path> path,
                                                 const PathPlacement& placement, const PathLimits& limits,
                                                 double sample_period)
    : arm_(arm), path_(std::move(path)), placement_(placement), limits_(limits) {
  const int n = arm.joints();
  if (!(sample_period > 0.0) || !std::isfinite(sample_period)) {
    throw std::invalid_argument(fmt::format("{}: the sample period must be finite and > 0, got {}", kWho, sample_period));
  }
  if (!(placement.ik_tolerance > 0.0) || !(placement.min_singular_value >= 0.0)) {
    throw std::invalid_argument(fmt::format("{}: ik_tolerance must be > 0 and min_singular_value >= 0", kWho));
  }
  tool_R_ = rpy_rotation(placement.tool_orientation);
  std::string why_not_planar;
  planar_ = PlanarArm::from(arm, why_not_planar);
  if (planar_) {
    ik_ = Ik::analytic_planar;
    rows_ = n == 2 ? std::vector<int>{0, 1} : std::vector<int>{0, 1, 5};
    // A planar arm's tool turns about z only: R_tool must be a rotation about z.
    if (n == 3 && std::abs(tool_R_(2, 2) - 1.0) > 1e-12) {
      throw std::invalid_argument(fmt::format("{}: a planar arm holds its tool turned about z only: tool_orientation must be "
                                              "[0, 0, yaw], got [{}, {}, {}]", kWho, placement.tool_orientation(0),
                                              placement.tool_orientation(1), placement.tool_orientation(2)));
    }
    tool_yaw_ = std::atan2(tool_R_(1, 0), tool_R_(0, 0));
  } else if (n == 6) {
    ik_ = Ik::numerical;
    rows_ = {0, 1, 2, 3, 4, 5};
    if (placement.start.size() != 6) {
      throw std::invalid_argument(fmt::format("{}: the numerical IK needs a start guess of 6 joint angles, got {}", kWho,
                                              placement.start.size()));
    }
  } else {
    throw std::invalid_argument(fmt::format("{}: no IK for {} ({} joints): the analytic IK needs a planar arm ({}); the numerical "
                                            "one six joints", kWho, arm.source(), n, why_not_planar));
  }

  lap_ = path_->lap_time();
  const double ratio = lap_ / sample_period;
  const std::int64_t samples = std::min<std::int64_t>(std::max<std::int64_t>(std::llround(ratio), 1), kMaxSamples);
  step_ = lap_ / static_cast<double>(samples);
  table_.reserve(static_cast<std::size_t>(samples));
  min_sigma_ = std::numeric_limits<double>::infinity();
  auto fail = [&](double t, const std::string& why) {
    const CartesianReference c = path_->cartesian(t);
    const PlacedPoint x = place(placement_, c);
    throw std::domain_error(fmt::format("at t = {} s, p = ({}, {}, {}) m (path point ({}, {}) m): {}", t, x.p(0), x.p(1),
                                        x.p(2), c.p(0), c.p(1), why));
  };
  for (std::int64_t i = 0; i <= samples; ++i) {
    const double t = static_cast<double>(i) * step_;
    const double tl = i == samples ? 0.0 : t;  // the lap's end is its start point again
    try {
      double sigma = 0.0;
      JointReferenceN r = solve(tl, table_.empty() ? nullptr : &table_.back().q, &sigma);
      if (i == samples) {
        const VecX gap = (r.q - table_.front().q).cwiseAbs();
        Eigen::Index worst = 0;
        if (gap.maxCoeff(&worst) > kClosure) {
          throw std::domain_error(fmt::format("the lap does not close: joint {} ends at {} rad, it started at {} rad (the path "
                                              "winds around a joint or the IK changes branch; a lap must repeat)",
                                              worst + 1, r.q(worst), table_.front().q(worst)));
        }
        break;
      }
      min_sigma_ = std::min(min_sigma_, sigma);
      table_.push_back(std::move(r));
    } catch (const std::domain_error& e) {
      fail(t, e.what());
    }
  }
}

MatX CartesianJointReference::task_jacobian(const VecX& q) const {
  const MatX J = arm_.jacobian(q);
  MatX Jr(rows_.size(), J.cols());
  for (std::size_t k = 0; k < rows_.size(); ++k) Jr.row(static_cast<Eigen::Index>(k)) = J.row(rows_[k]);
  return Jr;
}

PlacedPoint CartesianJointReference::cartesian(double t) const { return place(placement_, path_->cartesian(t)); }

JointReferenceN CartesianJointReference::solve(double tl, const VecX* near, double* sigma_out) const {
  const CartesianReference c = path_->cartesian(tl);
  const PlacedPoint x = place(placement_, c);
  if (!x.p.allFinite() || !x.dp.allFinite() || !x.ddp.allFinite()) throw std::domain_error("the reference is not finite");
  if (!(x.dp.norm() <= limits_.max_speed)) {
    throw std::domain_error(fmt::format("speed {} m/s > max_speed = {} m/s", x.dp.norm(), limits_.max_speed));
  }
  if (!(x.ddp.norm() <= limits_.max_accel)) {
    throw std::domain_error(fmt::format("acceleration {} m/s^2 > max_accel = {} m/s^2", x.ddp.norm(), limits_.max_accel));
  }
  const int n = arm_.joints();
  const double tol = placement_.ik_tolerance;
  JointReferenceN r;
  if (ik_ == Ik::analytic_planar) {
    const double off = x.p(2) - planar_->plane_z();
    if (!(std::abs(off) <= tol)) {
      throw std::domain_error(fmt::format("not in the arm's plane z = {} m ({} m off it): place the path in it "
                                          "(task.placement origin and rotation)", planar_->plane_z(), off));
    }
    r.q = planar_->solve(x.p.head<2>(), tool_yaw_, placement_.elbow_positive);
    for (int i = 0; i < n; ++i) r.q(i) = nearest_turn(r.q(i), near ? (*near)(i) : 0.0);
    // The closed form is exact; this checks it against the model's FK (the arm's own kinematics).
    const Eigen::Isometry3d pose = arm_.tool_pose(r.q);
    const double dyaw = std::remainder(std::atan2(pose.linear()(1, 0), pose.linear()(0, 0)) - tool_yaw_, 2.0 * kPi);
    if (!((pose.translation() - x.p).norm() <= tol) || (n == 3 && !(std::abs(dyaw) <= tol))) {
      throw std::domain_error(fmt::format("the analytic IK misses the point by {} m (tool yaw by {} rad) > ik_tolerance = {}",
                                          (pose.translation() - x.p).norm(), n == 3 ? dyaw : 0.0, tol));
    }
  } else {
    const VecX start = near ? *near : VecX(Eigen::Map<const VecX>(placement_.start.data(), n));
    const PoseSolve s = solve_pose(arm_, x.p, tool_R_, start, tol);
    if (!s.converged) {
      throw std::domain_error(fmt::format("the IK did not converge: after {} iterations the position error is {} m, the "
                                          "orientation error {} rad (ik_tolerance = {}); out of reach or too far from {}",
                                          s.iterations, s.position_error, s.orientation_error, tol,
                                          near ? "the previous sample" : "task.placement.start"));
    }
    r.q = s.q;
  }
  const MatX Jr = task_jacobian(r.q);
  // σ_min(J_r) = √λ_min(J_rᵀ J_r): a third of the instructions of a JacobiSVD of the 6×6 J_r, and
  // exact enough for a floor (λ's rounding is ~1e-16·σ_max², far below min_singular_value²).
  const Eigen::SelfAdjointEigenSolver<MatX> eig(Jr.transpose() * Jr, Eigen::EigenvaluesOnly);
  const double sigma = std::sqrt(std::max(0.0, eig.eigenvalues().minCoeff()));
  if (sigma_out != nullptr) *sigma_out = sigma;
  if (!(sigma >= placement_.min_singular_value)) {
    throw std::domain_error(fmt::format("too near a singularity: the smallest singular value of the Jacobian is {} < {} "
                                        "(min_singular_value) at q = [{}]", sigma, placement_.min_singular_value,
                                        fmt::join(r.q.data(), r.q.data() + n, ", ")));
  }
  VecX xd = VecX::Zero(static_cast<Eigen::Index>(rows_.size()));
  VecX xdd = VecX::Zero(xd.size());
  for (std::size_t k = 0; k < rows_.size(); ++k) {
    if (rows_[k] < 3) {  // ω = ω̇ = 0: a fixed orientation
      xd(static_cast<Eigen::Index>(k)) = x.dp(rows_[k]);
      xdd(static_cast<Eigen::Index>(k)) = x.ddp(rows_[k]);
    }
  }
  const Eigen::PartialPivLU<MatX> lu(Jr);
  r.dq = lu.solve(xd);
  const VecX bias = arm_.jacobian_dot_times_dq(r.q, r.dq);
  VecX bias_r(xd.size());
  for (std::size_t k = 0; k < rows_.size(); ++k) bias_r(static_cast<Eigen::Index>(k)) = bias(rows_[k]);
  r.ddq = lu.solve(xdd - bias_r);
  return r;
}

JointReferenceN CartesianJointReference::at(double t) const {
  const double tl = time_in_lap(t, lap_, kWho);
  const double x = tl / step_;
  const double k = std::round(x);
  const std::size_t index = static_cast<std::size_t>(k) % table_.size();
  if (std::abs(x - k) <= kOnSample * std::max(1.0, x)) return table_[index];
  return solve(tl, &table_[index].q);
}

}  // namespace fdcmac
