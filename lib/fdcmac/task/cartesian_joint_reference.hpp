// CartesianJointReference: a Cartesian path (the square of SPEC §2 or any path of the library,
// task/path.hpp) placed in an n-joint arm's workspace (task/path_placement.hpp) with a fixed tool
// orientation, as the joint reference the n-joint simulator follows (issue 15 item 4):
//   qd = IK(p_base, R_tool)        analytic for a planar arm of 2 or 3 joints (task/arm_ik.hpp:
//                                  two joints hold the point only, three also the tool yaw),
//                                  damped least squares for six joints, warm-started along the lap
//                                  from `start`, each sample to `ik_tolerance` (m, rad)
//   q̇d = J_r⁻¹ ẋ_r,   q̈d = J_r⁻¹ (ẍ_r − (J̇ q̇d)_r)
// where _r keeps the task rows of the geometric Jacobian (vx vy; vx vy ωz; all six) and
// ẋ = [ṗ; 0], ẍ = [p̈; 0] (fixed orientation: ω = ω̇ = 0). J_r is square, so J_r⁻¹ = J⁺.
// Redundant arms (7 joints or more, issue 28 item 5): the six task rows leave n − 6 directions
// of self-motion, which a point-by-point IK would leave to chance. The reference is instead the
// solution of the second-order closed-loop IK (J⁺ = Jᵀ(J Jᵀ)⁻¹, N = I − J⁺J the null-space
// projector, e the pose error of arm_ik.hpp, q_p = `posture`, default `start`):
//   q̈d = J⁺ (ẍ + K_d (ẋ − J q̇d) + K_p e − J̇ q̇d) + N (k_p (q_p − qd) − k_d q̇d)
// with K_p = ω_t², K_d = 2ω_t, ω_t = 50 rad/s (the task error decays in 0.1 s and stays at the
// integration error), k_p = ω_n², k_d = 2ω_n, ω_n = max(2 rad/s, 8 / lap) (the posture pull
// settles within a lap). It starts at damped least squares from `start` (q̇d = J⁺ẋ) and is
// integrated by RK4 at the sample period lap after lap until a lap repeats (q and q̇ back to
// their values at its start within 1e-9), at most 30 laps; that lap is the table. So J q̇d = ẋ
// and J q̈d + J̇ q̇d = ẍ hold up to the feedback of e, q(t) is the integral of q̇d(t), which is
// that of q̈d(t), and the self-motion is a damped pull toward the posture, bounded for ever.
// Every reference (all arms) passes a branch check: between two samples each joint moves as its
// velocity says, |q_{k+1} − q_k − (q̇_k + q̇_{k+1}) Δt/2| ≤ 0.01 rad (a jump to another IK branch
// moves it by far more), and with `start` the lap's first sample lies within π/4 of it per joint.
// Tabulated once at construction at N = lap / sample_period points (sample_period: the plant
// step, at which the simulator asks; at most 2^17 points, then lap / 2^17): a sample time is a
// look-up, any other t is solved from the nearest sample (the same branch). Joint angles are
// continued along the lap (an analytic angle is taken within π of the previous sample's), so q(t)
// is continuous; the lap must close: the solution after the last sample, back at the first point,
// must be the first sample's (else the path winds around a joint or changes branch).
// Every sample is checked at construction: on the arm's plane (planar arms), reachable, the IK
// converged, σ_min(J_r) ≥ min_singular_value, |ṗ| ≤ max_speed, |p̈| ≤ max_accel, and the FK of qd
// back on the placed point within ik_tolerance; the first failure throws std::domain_error
// "at t = … s, p = (x, y, z) m (path point (u, v) m): why".
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fdcmac/model/arm_dynamics.hpp"
#include "fdcmac/task/arm_ik.hpp"
#include "fdcmac/task/joint_reference.hpp"
#include "fdcmac/task/plane_trajectory.hpp"
#include "fdcmac/task/path_check.hpp"
#include "fdcmac/task/path_placement.hpp"

namespace fdcmac {

class CartesianJointReference final : public JointReferenceSource {
 public:
  enum class Ik { analytic_planar, numerical, redundant };

  // Keeps a reference to `arm` (which must outlive this). Throws std::invalid_argument for an
  // arm without an IK here (neither planar with 2 or 3 joints nor 6 joints or more), a tool orientation
  // a planar three-joint arm cannot hold (not a rotation about z), a `start` of the wrong length
  // or a bad sample_period / tolerance; std::domain_error for the first bad sample (above).
  CartesianJointReference(const ArmDynamics& arm, std::unique_ptr<const PlaneTrajectory> path, const PathPlacement& placement,
                          const PathLimits& limits, double sample_period);

  int joints() const override { return arm_.joints(); }
  double lap_time() const override { return lap_; }
  JointReferenceT<VecX> at(double t) const override;

  Ik ik() const { return ik_; }
  std::size_t samples() const { return table_.size(); }
  // The placed Cartesian reference at t (base frame).
  PlacedPoint cartesian(double t) const;
  // The task Jacobian J_r(q) (rows above).
  MatX task_jacobian(const VecX& q) const;
  // Smallest σ of J_r over the tabulated lap.
  double min_singular_value() const { return min_sigma_; }
  // Redundant arms: the laps integrated until one repeated (0 for the other IKs).
  int settling_laps() const { return settling_laps_; }

 private:
  // The exact reference at lap time tl, its angles continued from `near` (none: the first
  // sample, started from `start` or taken in (−π, π]); σ_min(J_r) into *sigma. Throws
  // std::domain_error "why".
  JointReferenceT<VecX> solve(double tl, const VecX* near, double* sigma = nullptr) const;
  // The placed point at lap time tl, finite and within max_speed and max_accel (else throws
  // std::domain_error "why").
  PlacedPoint checked_point(double tl) const;
  // σ_min(J_r(q)); throws std::domain_error below min_singular_value.
  double checked_sigma(const VecX& q) const;
  // Redundant arms: q̈d of the closed-loop IK above at time t (any, wrapped into the lap), and
  // one RK4 step of h from `from` at time t; the table, lap after lap until one repeats.
  VecX redundant_acceleration(double t, const VecX& q, const VecX& dq) const;
  JointReferenceT<VecX> redundant_step(const JointReferenceT<VecX>& from, double t, double h) const;
  void tabulate_redundant();
  // The branch check above (all IKs); throws std::domain_error "at t = … s: why".
  void check_branch() const;

  const ArmDynamics& arm_;
  std::unique_ptr<const PlaneTrajectory> path_;
  PathPlacement placement_;
  PathLimits limits_;
  Ik ik_ = Ik::numerical;
  std::optional<PlanarArm> planar_;
  Eigen::Matrix3d tool_R_;
  double tool_yaw_ = 0.0;
  std::vector<int> rows_;
  double lap_ = 0.0;
  double step_ = 0.0;  // s between samples
  std::vector<JointReferenceT<VecX>> table_;
  double min_sigma_ = 0.0;
  VecX posture_;                          // redundant arms: q_p
  double task_kp_ = 0.0, task_kd_ = 0.0;  // 1/s², 1/s
  double null_kp_ = 0.0, null_kd_ = 0.0;  // 1/s², 1/s
  int settling_laps_ = 0;
};

}  // namespace fdcmac
