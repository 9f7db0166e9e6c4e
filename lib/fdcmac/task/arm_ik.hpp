// Inverse kinematics of an n-joint arm (issue 15 item 4), for Cartesian references with a fixed
// tool orientation, through the ArmDynamics seam (tool pose, geometric Jacobian):
//   - PlanarArm: the analytic IK of a planar arm of 2 or 3 revolute joints about the base's +z.
//     Its geometry is read from the model at q = 0: joint i sits at c_i = (p_x − J_vy,i, p_y + J_vx,i)
//     (a revolute column about z is ẑ × (p − c_i)), link i is a_i = c_{i+1} − c_i (the last one
//     ends at the tool), l_i = |a_i|, α_i = atan2(a_i); then, with θ_i = q_1 + … + q_i,
//       p(q) = c_1 + Σ_i l_i (cos(θ_i + α_i), sin(θ_i + α_i)),   tool yaw ψ(q) = ψ_0 + θ_n.
//     The closed form is checked against the model's FK at three configurations (1e-12 m, rad).
//     Three joints: θ_3 = φ − ψ_0 for the tool yaw φ, the wrist w = p − l_3 e(θ_3 + α_3); then
//     (two joints: w = p) the two-link IK on w − c_1:
//       cos γ = (r² − l_1² − l_2²)/(2 l_1 l_2),  γ = ±acos (the `elbow` sign; γ = q2 on an arm
//       without offsets, the thesis's branch is −),  β_1 = atan2(w) − atan2(l_2 sin γ, l_1 + l_2 cos γ),
//       q_1 = β_1 − α_1,  q_2 = γ + α_1 − α_2,  q_3 = θ_3 − q_1 − q_2.
//   - solve_pose: damped least squares on the 6-D pose error of an arm of six joints or more,
//       e = [p* − p(q); rotation vector of R* R(q)ᵀ],  Δq = Jᵀ (J Jᵀ + λ² I)⁻¹ e,  λ = 1e-3,
//     each step at most 0.5 rad (max-norm), until |e_p| ≤ tol (m) and |e_R| ≤ tol (rad). λ keeps
//     the step bounded near a singularity and does not move the solution (e = 0 at the fixed point).
//     Cost per iteration: one tool pose, one Jacobian, one 6×6 solve. On a redundant arm (n > 6)
//     Δq is the minimum-norm step, so the solution is the one nearest the start to first order;
//     the posture along a lap is the reference's business (task/cartesian_joint_reference.hpp).
#pragma once

#include <optional>
#include <string>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fdcmac/model/arm_dynamics.hpp"

namespace fdcmac {

// R = Rz(yaw) Ry(pitch) Rx(roll) (the URDF rpy convention), rpy = (roll, pitch, yaw) in rad.
Eigen::Matrix3d rpy_rotation(const Eigen::Vector3d& rpy);

class PlanarArm {
 public:
  // Reads the geometry of `arm` at q = 0. Returns an empty optional with `why` set when the arm
  // has not 2 or 3 joints, a joint axis is not the base's +z, or the closed form does not match
  // its FK (e.g. a prismatic joint).
  static std::optional<PlanarArm> from(const ArmDynamics& arm, std::string& why);

  int joints() const { return n_; }
  double plane_z() const { return z0_; }     // m: the arm moves in the plane z = plane_z
  double length(int i) const { return l_[i]; }  // m, link i (0-based)

  // The tool position in the arm's plane (x, y) and yaw at q.
  Eigen::Vector2d position(const Eigen::VectorXd& q) const;
  double tool_yaw(const Eigen::VectorXd& q) const;

  // IK for the tool at (x, y) (and yaw φ with three joints). `elbow_positive` picks the sign of
  // γ. Throws std::domain_error "out of reach: …" when |cos γ| > 1.
  Eigen::VectorXd solve(const Eigen::Vector2d& p, double yaw, bool elbow_positive) const;

 private:
  int n_ = 0;
  Eigen::Vector2d c1_;
  double z0_ = 0.0, psi0_ = 0.0;
  double l_[3] = {0, 0, 0}, alpha_[3] = {0, 0, 0};
};

struct PoseSolve {
  Eigen::VectorXd q;
  bool converged = false;
  int iterations = 0;
  double position_error = 0.0;     // m, |p* − p(q)| at the end
  double orientation_error = 0.0;  // rad, angle of R* R(q)ᵀ at the end
};

// The pose error [p* − p(q); rotation vector of R* R(q)ᵀ] (m, rad), base frame.
Eigen::Matrix<double, 6, 1> pose_error(const ArmDynamics& arm, const Eigen::VectorXd& q, const Eigen::Vector3d& p,
                                       const Eigen::Matrix3d& R);

// Damped least squares from `start` (one angle per joint, 6 joints or more) to the tool pose
// (p, R), at most `max_iterations` steps. Throws std::invalid_argument for fewer joints.
PoseSolve solve_pose(const ArmDynamics& arm, const Eigen::Vector3d& p, const Eigen::Matrix3d& R, const Eigen::VectorXd& start,
                     double tolerance, int max_iterations = 100);

}  // namespace fdcmac
