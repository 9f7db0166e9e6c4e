// RigidBodyChain: the dynamics of a serial chain of rigid bodies, one joint (revolute or
// prismatic) per body, allocation-free per call (issue 15 item 7: one q̈ of the UR5 through KDL's
// JntToMass + RNE took 31.9k instructions, through this 12.4k; issue 24: 7.9k, then ≈ 5.5k,
// docs/performance.md).
// UrdfArm builds one from its KDL chain (fixed segments merged into the body before them) and
// checks it against KDL in its tests.
//
// Frames: body i's frame is placed in its parent's (body i−1, or the base) by
//   x_parent = R_i(q_i) x_i + p_i(q_i),  R_i = R0_i Rot(a_i, q_i), p_i = p0_i   (revolute)
//                                        R_i = R0_i,            p_i = p0_i + R0_i a_i q_i (prismatic)
// with a_i the unit joint axis in body i's frame (Rodrigues: Rot(a, θ) = cθ I + sθ [a]× + (1 − cθ) a aᵀ).
// A body whose R0 (in the turned frames below) is a quarter turn about x, y or z, to 1e-15 in
// each entry, takes it exactly and applies R as Rz(q) and a signed permutation (4
// multiplications instead of 9; a URDF's rpy of ±π/2 is such a turn).
// Spatial vectors in body coordinates (Featherstone, Rigid Body Dynamics Algorithms, 2008, ch. 2):
// motion [ω; v] (v the velocity of the body point at the frame origin), force [n; f] (n about the
// origin). A body's inertia is (m, h = m c, I_o) with c its centre of mass and I_o its rotational
// inertia about the frame origin, so  I·[ω; v] = [I_o ω + h × v; m v − h × ω].
//   bias (RNE at q̈ = 0, base acceleration −g):  V_i = X_i V_{i−1} + S_i q̇_i,
//     A_i = X_i A_{i−1} + V_i ×m S_i q̇_i,  F_i = I_i A_i + V_i ×f I_i V_i,  backward:
//     τ_i = S_iᵀ F_i,  F_{i−1} += X_iᵀ F_i                                 → V(q, q̇) + G(q)
//     (computed outwards in the classical form: ω, ω̇ and the origin's linear acceleration a,
//     F_i = [I_o ω̇ + ω × I_o ω + h × a; m a + ω̇ × h + ω × (ω × h)], the same force)
//   inverse dynamics: the same with A_i += S_i q̈_i                       → M q̈ + V + G
//   mass matrix (composite rigid bodies): Ic_i = I_i + X_{i+1}ᵀ Ic_{i+1} X_{i+1},
//     M_ii = S_iᵀ Ic_i S_i,  M_ji = S_jᵀ (X_{j+1}ᵀ ⋯ X_iᵀ Ic_i S_i)  for j < i
//   forward dynamics: q̈ = M⁻¹ (τ − V − G) by a Cholesky factorisation (M ≻ 0).
// The placements (R_i, p_i) of the last two q are reused when a call has one of them, and with
// each the factor of M and V + G at its last q̇: a call at a state already seen recomputes
// neither (the same values, bit for bit, as recomputing them).
// Internally each body's frame is turned so that its joint axis is e_z (rigid_body_chain.cpp).
// Not thread-safe: the calls share workspaces (each run owns its arm).
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace fdcmac {

// A body's rigid-body inertia about its frame origin, in its frame: m (kg), h = m c (kg·m),
// I_o (kg·m²).
struct BodyInertia {
  double m = 0.0;
  Eigen::Vector3d h = Eigen::Vector3d::Zero();
  Eigen::Matrix3d I = Eigen::Matrix3d::Zero();
};

struct ChainBody {
  Eigen::Matrix3d R0 = Eigen::Matrix3d::Identity();  // body axes in the parent at q = 0
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();      // body origin in the parent at q = 0, m
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   // unit joint axis in the body frame
  bool prismatic = false;
  BodyInertia inertia;
};

class RigidBodyChain {
 public:
  RigidBodyChain() = default;
  // `tool`: the tool frame in the last body's frame; `gravity`: m/s², base frame. Throws
  // std::invalid_argument without bodies or for an axis that is not a unit vector.
  RigidBodyChain(std::vector<ChainBody> bodies, const Eigen::Isometry3d& tool, const Eigen::Vector3d& gravity);
  RigidBodyChain(const RigidBodyChain& other);  // its own workspaces
  RigidBodyChain& operator=(const RigidBodyChain& other);
  RigidBodyChain(RigidBodyChain&&) noexcept;
  RigidBodyChain& operator=(RigidBodyChain&&) noexcept;
  ~RigidBodyChain();

  int joints() const { return static_cast<int>(bodies_.size()); }
  const std::vector<ChainBody>& bodies() const { return bodies_; }

  // Outputs are sized by the caller (n, n×n); nothing is allocated.
  void mass_matrix(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::MatrixXd> m) const;
  void bias(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& dq,
            Eigen::Ref<Eigen::VectorXd> out) const;
  // τ = M(q) q̈ + V(q, q̇) + G(q) in one RNE pass (the computed-torque law's M̂ a + V̂ + Ĝ).
  void inverse_dynamics(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& dq,
                        const Eigen::Ref<const Eigen::VectorXd>& ddq, Eigen::Ref<Eigen::VectorXd> out) const;
  void forward_dynamics(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& dq,
                        const Eigen::Ref<const Eigen::VectorXd>& tau, Eigen::Ref<Eigen::VectorXd> ddq) const;
  // M(q)⁻¹ = L⁻ᵀ L⁻¹ from the Cholesky factor L of M(q) (the one forward_dynamics solves with),
  // exactly symmetric.
  void inverse_mass_matrix(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::MatrixXd> out) const;
  // The tool frame's origin in the base frame, m.
  Eigen::Vector3d tool_position(const Eigen::Ref<const Eigen::VectorXd>& q) const;

 private:
  void place(const Eigen::Ref<const Eigen::VectorXd>& q) const;  // R_i, p_i of every body
  // M at the placement of the last place().
  void placed_mass_matrix(Eigen::Ref<Eigen::MatrixXd> m) const;
  // The RNE at the last placement: V + G, plus M q̈ when ddq is given.
  void placed_rne(const Eigen::Ref<const Eigen::VectorXd>& dq, const Eigen::Ref<const Eigen::VectorXd>* ddq,
                  Eigen::Ref<Eigen::VectorXd> out) const;
  // At the last placement, each computed once per placement (V + G once per q̇): V + G, and the
  // Cholesky factor of M (lower triangle).
  const Eigen::VectorXd& placed_bias(const Eigen::Ref<const Eigen::VectorXd>& dq) const;
  const Eigen::MatrixXd& placed_factor() const;

  std::vector<ChainBody> bodies_;
  Eigen::Isometry3d tool_ = Eigen::Isometry3d::Identity();
  Eigen::Vector3d gravity_ = Eigen::Vector3d::Zero();
  // The bodies in the recursions' own form and their workspaces (rigid_body_chain.cpp).
  struct Work;
  std::shared_ptr<Work> work_;
};

}  // namespace fdcmac
