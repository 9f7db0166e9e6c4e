// CartesianJointReference (lib/fdcmac/task/cartesian_joint_reference.hpp).
#include "fdcmac/task/cartesian_joint_reference.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Cholesky>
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
// Branch check: a joint's step between samples against the trapezoid of its velocities. The
// trapezoid's error is Δt³|q⃛|/12 (1e-10 rad at 1 ms for |q⃛| ~ 1 rad/s³) and the IK tolerance's
// effect on q below 1e-8: far below this; a change of IK branch moves a joint by ≥ 0.1 rad.
constexpr double kBranchJump = 0.01;
// The lap's first sample within this of `start` per joint (rad): a start guess is a rough pose,
// so it may be off by tens of degrees; farther, the IK converged to another branch than meant.
constexpr double kFarFromStart = kPi / 4;
// Redundant arms (header): the gains of the closed-loop IK and the settling of the lap.
constexpr double kTaskOmega = 50.0;   // rad/s
constexpr double kNullOmega = 2.0;    // rad/s, at least; 8 / lap for short laps
constexpr double kSettled = 1e-9;     // rad, rad/s: a lap repeats
constexpr int kMaxSettlingLaps = 30;

std::string angles_text(const VecX& q) { return fmt::format("[{}]", fmt::join(q.data(), q.data() + q.size(), ", ")); }

// x − 2πk, the k that brings it nearest `near`.
double nearest_turn(double x, double near) { return x - 2.0 * kPi * std::round((x - near) / (2.0 * kPi)); }

}  // namespace

CartesianJointReference::CartesianJointReference(const ArmDynamics& arm, std::unique_ptr<const PlaneTrajectory> path,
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
      throw std::invalid_argument(fmt::format("a planar arm holds its tool turned about z only: tool_orientation must be "
                                              "[0, 0, yaw], got [{}, {}, {}]", placement.tool_orientation(0),
                                              placement.tool_orientation(1), placement.tool_orientation(2)));
    }
    tool_yaw_ = std::atan2(tool_R_(1, 0), tool_R_(0, 0));
  } else if (n >= 6) {
    ik_ = n == 6 ? Ik::numerical : Ik::redundant;
    rows_ = {0, 1, 2, 3, 4, 5};
    if (placement.start.size() != static_cast<std::size_t>(n)) {
      throw std::invalid_argument(fmt::format("the numerical IK needs a start guess of {} joint angles (task.placement.start), "
                                              "got {}", n, placement.start.size()));
    }
    const std::vector<double>& posture = placement.posture.empty() ? placement.start : placement.posture;
    if (posture.size() != static_cast<std::size_t>(n)) {
      throw std::invalid_argument(fmt::format("the posture of a redundant arm needs {} joint angles (task.placement.posture), "
                                              "got {}", n, posture.size()));
    }
    posture_ = Eigen::Map<const VecX>(posture.data(), n);
  } else {
    throw std::invalid_argument(fmt::format("no IK for {} ({} joints, {}): Cartesian paths are supported on planar arms of 2 or 3 "
                                            "revolute joints about the base's z (analytic IK) and on arms of 6 joints or more "
                                            "(damped least squares on the tool pose, from task.placement.start; beyond 6 joints "
                                            "with the self-motion pulled toward task.placement.posture); give this arm a "
                                            "joint_task instead", arm.source(), n, why_not_planar));
  }

  lap_ = path_->lap_time();
  const double ratio = lap_ / sample_period;
  const std::int64_t samples = std::min<std::int64_t>(std::max<std::int64_t>(std::llround(ratio), 1), kMaxSamples);
  step_ = lap_ / static_cast<double>(samples);
  table_.reserve(static_cast<std::size_t>(samples));
  min_sigma_ = std::numeric_limits<double>::infinity();
  if (ik_ == Ik::redundant) {
    tabulate_redundant();
    check_branch();
    return;
  }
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
      JointReferenceT<VecX> r = solve(tl, table_.empty() ? nullptr : &table_.back().q, &sigma);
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
  check_branch();
}

void CartesianJointReference::check_branch() const {
  const int n = arm_.joints();
  if (ik_ != Ik::analytic_planar) {
    const VecX start = Eigen::Map<const VecX>(placement_.start.data(), n);
    Eigen::Index j = 0;
    if ((table_.front().q - start).cwiseAbs().maxCoeff(&j) > kFarFromStart) {
      throw std::domain_error(fmt::format("at t = 0 s: the lap starts far from task.placement.start: joint {} at {} rad, start {} "
                                          "rad (more than pi/4 off; the IK found another branch: q = {}); give a start nearer "
                                          "the pose meant", j + 1, table_.front().q(j), start(j), angles_text(table_.front().q)));
    }
  }
  for (std::size_t k = 0; k + 1 < table_.size(); ++k) {
    const JointReferenceT<VecX>& a = table_[k];
    const JointReferenceT<VecX>& b = table_[k + 1];
    const VecX off = (b.q - a.q - 0.5 * step_ * (a.dq + b.dq)).cwiseAbs();
    Eigen::Index j = 0;
    if (off.maxCoeff(&j) > kBranchJump) {
      throw std::domain_error(fmt::format("at t = {} s: joint {} jumps from {} to {} rad in {} s, {} rad more than its velocity "
                                          "accounts for: the IK changed branch (q = {} then {})", static_cast<double>(k + 1) * step_,
                                          j + 1, a.q(j), b.q(j), step_, off(j), angles_text(a.q), angles_text(b.q)));
    }
  }
}

PlacedPoint CartesianJointReference::checked_point(double tl) const {
  const CartesianReference c = path_->cartesian(tl);
  const PlacedPoint x = place(placement_, c);
  if (!x.p.allFinite() || !x.dp.allFinite() || !x.ddp.allFinite()) throw std::domain_error("the reference is not finite");
  if (!(x.dp.norm() <= limits_.max_speed)) {
    throw std::domain_error(fmt::format("speed {} m/s > max_speed = {} m/s", x.dp.norm(), limits_.max_speed));
  }
  if (!(x.ddp.norm() <= limits_.max_accel)) {
    throw std::domain_error(fmt::format("acceleration {} m/s^2 > max_accel = {} m/s^2", x.ddp.norm(), limits_.max_accel));
  }
  return x;
}

double CartesianJointReference::checked_sigma(const VecX& q) const {
  const MatX Jr = task_jacobian(q);
  // σ_min(J_r) = √λ_min(J_rᵀ J_r) (J_r J_rᵀ on a redundant arm, whose J_rᵀ J_r has n − 6 zeros):
  // a third of the instructions of a JacobiSVD of the 6×6 J_r, and exact enough for a floor
  // (λ's rounding is ~1e-16·σ_max², far below min_singular_value²).
  const MatX gram = Jr.rows() < Jr.cols() ? MatX(Jr * Jr.transpose()) : MatX(Jr.transpose() * Jr);
  const Eigen::SelfAdjointEigenSolver<MatX> eig(gram, Eigen::EigenvaluesOnly);
  const double sigma = std::sqrt(std::max(0.0, eig.eigenvalues().minCoeff()));
  if (!(sigma >= placement_.min_singular_value)) {
    throw std::domain_error(fmt::format("too near a singularity: the smallest singular value of the Jacobian is {} < {} "
                                        "(min_singular_value) at q = [{}]", sigma, placement_.min_singular_value,
                                        fmt::join(q.data(), q.data() + q.size(), ", ")));
  }
  return sigma;
}

VecX CartesianJointReference::redundant_acceleration(double t, const VecX& q, const VecX& dq) const {
  double tl = t - lap_ * std::floor(t / lap_);
  if (!(tl < lap_)) tl = 0.0;  // t a whole number of laps, rounded up
  const PlacedPoint x = place(placement_, path_->cartesian(std::max(tl, 0.0)));
  const Eigen::Matrix<double, 6, 1> e = pose_error(arm_, q, x.p, tool_R_);
  const MatX J = arm_.jacobian(q);
  Eigen::Matrix<double, 6, 1> xd, xdd;
  xd << x.dp, Eigen::Vector3d::Zero();
  xdd << x.ddp, Eigen::Vector3d::Zero();
  const Eigen::Matrix<double, 6, 1> a =
      xdd + task_kd_ * (xd - J * dq) + task_kp_ * e - arm_.jacobian_dot_times_dq(q, dq).head<6>();
  const Eigen::LLT<Eigen::Matrix<double, 6, 6>> llt(J * J.transpose());
  if (llt.info() != Eigen::Success) throw std::domain_error(fmt::format("the Jacobian is singular at q = {}", angles_text(q)));
  const VecX w = null_kp_ * (posture_ - q) - null_kd_ * dq;  // toward the posture, damped
  return J.transpose() * llt.solve(a) + w - J.transpose() * llt.solve(J * w);
}

JointReferenceT<VecX> CartesianJointReference::redundant_step(const JointReferenceT<VecX>& from, double t, double h) const {
  // Classical RK4 on (q, q̇); from.ddq is the first stage's acceleration.
  const VecX& q = from.q;
  const VecX& v1 = from.dq;
  const VecX& a1 = from.ddq;
  const VecX v2 = v1 + 0.5 * h * a1;
  const VecX a2 = redundant_acceleration(t + 0.5 * h, q + 0.5 * h * v1, v2);
  const VecX v3 = v1 + 0.5 * h * a2;
  const VecX a3 = redundant_acceleration(t + 0.5 * h, q + 0.5 * h * v2, v3);
  const VecX v4 = v1 + h * a3;
  const VecX a4 = redundant_acceleration(t + h, q + h * v3, v4);
  JointReferenceT<VecX> r;
  r.q = q + (h / 6.0) * (v1 + 2.0 * v2 + 2.0 * v3 + v4);
  r.dq = v1 + (h / 6.0) * (a1 + 2.0 * a2 + 2.0 * a3 + a4);
  r.ddq = redundant_acceleration(t + h, r.q, r.dq);
  return r;
}

void CartesianJointReference::tabulate_redundant() {
  task_kp_ = kTaskOmega * kTaskOmega;
  task_kd_ = 2.0 * kTaskOmega;
  const double null_omega = std::max(kNullOmega, 8.0 / lap_);
  null_kp_ = null_omega * null_omega;
  null_kd_ = 2.0 * null_omega;
  const std::size_t samples = static_cast<std::size_t>(std::llround(lap_ / step_));
  double t_bad = 0.0;
  try {
    // The first point by damped least squares from `start`, at rest in the null space.
    const PlacedPoint x0 = checked_point(0.0);
    const int n = arm_.joints();
    const PoseSolve s = solve_pose(arm_, x0.p, tool_R_, Eigen::Map<const VecX>(placement_.start.data(), n), placement_.ik_tolerance);
    if (!s.converged) {
      throw std::domain_error(fmt::format("the IK did not converge: after {} iterations the position error is {} m, the "
                                          "orientation error {} rad (ik_tolerance = {}); out of reach or too far from "
                                          "task.placement.start", s.iterations, s.position_error, s.orientation_error,
                                          placement_.ik_tolerance));
    }
    JointReferenceT<VecX> r;
    r.q = s.q;
    const MatX J = arm_.jacobian(r.q);
    Eigen::Matrix<double, 6, 1> xd;
    xd << x0.dp, Eigen::Vector3d::Zero();
    r.dq = J.transpose() * (J * J.transpose()).llt().solve(xd);
    r.ddq = redundant_acceleration(0.0, r.q, r.dq);
    std::vector<JointReferenceT<VecX>> lap;
    lap.reserve(samples);
    for (int laps = 1;; ++laps) {
      lap.clear();
      const JointReferenceT<VecX> first = r;
      for (std::size_t k = 0; k < samples; ++k) {
        t_bad = static_cast<double>(k) * step_;
        lap.push_back(r);
        r = redundant_step(r, t_bad, step_);
        if (!r.q.allFinite() || !r.dq.allFinite()) throw std::domain_error("the closed-loop IK does not stay finite");
      }
      const double change = std::max((r.q - first.q).cwiseAbs().maxCoeff(), (r.dq - first.dq).cwiseAbs().maxCoeff());
      settling_laps_ = laps;
      if (change <= kSettled) break;
      if (laps == kMaxSettlingLaps) {
        t_bad = 0.0;
        throw std::domain_error(fmt::format("the self-motion does not settle into a repeating lap: after {} laps q or q̇ still "
                                            "changes by {} per lap (rad, rad/s; 1e-9 needed); a posture nearer the path, or "
                                            "a path away from singularities, helps", laps, change));
      }
    }
    table_ = std::move(lap);
    // Every sample of the lap kept: on the path (FK), away from singularities, within the limits.
    for (std::size_t k = 0; k < table_.size(); ++k) {
      t_bad = static_cast<double>(k) * step_;
      const PlacedPoint x = checked_point(t_bad);
      const Eigen::Matrix<double, 6, 1> e = pose_error(arm_, table_[k].q, x.p, tool_R_);
      if (!(e.head<3>().norm() <= placement_.ik_tolerance) || !(e.tail<3>().norm() <= placement_.ik_tolerance)) {
        throw std::domain_error(fmt::format("the closed-loop IK is off the path by {} m and {} rad > ik_tolerance = {}",
                                            e.head<3>().norm(), e.tail<3>().norm(), placement_.ik_tolerance));
      }
      min_sigma_ = std::min(min_sigma_, checked_sigma(table_[k].q));
    }
  } catch (const std::domain_error& e) {
    const CartesianReference c = path_->cartesian(t_bad);
    const PlacedPoint x = place(placement_, c);
    throw std::domain_error(fmt::format("at t = {} s, p = ({}, {}, {}) m (path point ({}, {}) m): {}", t_bad, x.p(0), x.p(1),
                                        x.p(2), c.p(0), c.p(1), e.what()));
  }
}

MatX CartesianJointReference::task_jacobian(const VecX& q) const {
  const MatX J = arm_.jacobian(q);
  MatX Jr(rows_.size(), J.cols());
  for (std::size_t k = 0; k < rows_.size(); ++k) Jr.row(static_cast<Eigen::Index>(k)) = J.row(rows_[k]);
  return Jr;
}

PlacedPoint CartesianJointReference::cartesian(double t) const { return place(placement_, path_->cartesian(t)); }

JointReferenceT<VecX> CartesianJointReference::solve(double tl, const VecX* near, double* sigma_out) const {
  const PlacedPoint x = checked_point(tl);
  const int n = arm_.joints();
  const double tol = placement_.ik_tolerance;
  JointReferenceT<VecX> r;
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
  const double sigma = checked_sigma(r.q);
  if (sigma_out != nullptr) *sigma_out = sigma;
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

JointReferenceT<VecX> CartesianJointReference::at(double t) const {
  const double tl = time_in_lap(t, lap_, kWho);
  const double x = tl / step_;
  const double k = std::round(x);
  const std::size_t index = static_cast<std::size_t>(k) % table_.size();
  if (std::abs(x - k) <= kOnSample * std::max(1.0, x)) return table_[index];
  if (ik_ == Ik::redundant) return redundant_step(table_[index], k * step_, tl - k * step_);  // the same ODE
  return solve(tl, &table_[index].q);
}

}  // namespace fdcmac
