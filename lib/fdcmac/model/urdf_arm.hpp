// UrdfArm: an n-joint serial arm read from a URDF robot description, its dynamics computed by
// Orocos KDL (issue 15). The description is parsed with urdfdom and converted to a KDL::Chain
// here (not with kdl_parser, whose Debian package pulls in ROS; see docs/architecture.md).
// The chain out of the description's tree (issue 28), as KDL's Tree::getChain takes it:
//   from `base` (a link name; default the root link) to `tip` (a link name; default: the one
//   leaf below `base` whose path holds every movable joint below `base`; several or none is an
//   error listing the candidate tips). Links off that path (self-collision frames, a camera
//   mount, fingers past the tip) are ignored; with `lump_past_tip` the links hanging below the
//   tip (fingers at their zero position) are lumped into the tip body as one rigid inertia.
//   Links without <inertial> are massless; mesh URIs are never opened.
//   Each link L on the path below `base`, with its parent joint J, becomes one KDL::Segment
//   whose frame is L's link frame:
//     joint axis and origin from J's <origin> (in the parent link frame), f_tip = J's <origin>,
//     inertia = L's <inertial> with its COM relative to L's link frame — KDL expresses a
//     segment's inertia in the segment's (tip) frame, which with this construction is the link
//     frame, so a point mass at the far end of a link has COM (L, 0, 0), not 0 (the
//     factor-of-two trap of issue 15).
//   `base` is the fixed base (its inertia is ignored, and so is everything above it); fixed
//   joints are kept as Joint::None segments (folded into their moving body by RigidBodyChain);
//   the tool frame is the frame of `tip`.
// Checks at load (each refusal a ConfigError naming the source, the link or joint and the value):
//   the text at most kMaxDescriptionBytes and at most kMaxDescriptionJoints <joint> elements
//   (counted before parsing, so a huge description costs nothing to refuse); every link the
//   child of at most one joint (a tree: no loops); every movable joint's axis finite and
//   non-zero; every <inertial> in the file physical: mass finite and > 0 (mass 0 with a zero
//   inertia is a massless frame, as published by some makers), the inertia about the COM
//   symmetric positive semi-definite (a slender rod's zero moment about its own axis is an
//   allowed idealisation) with principal moments satisfying the triangle inequalities
//   I_a <= I_b + I_c (to 1e-9 relative); M(0) positive definite.
//   M(q) q̈ + V(q, q̇) + G(q) = τ:  V = JntToCoriolis, G = JntToGravity (gravity a base-frame
//   vector), J = ChainJntToJacSolver (reference point the tool, base axes: rows vx vy vz ωx ωy
//   ωz), J̇q̇ = ChainJntToJacDotSolver (hybrid), FK = ChainFkSolverPos_recursive. M, V + G, q̈ and
//   the tool position — the per-step calls — come from a RigidBodyChain built from the KDL chain
//   (model/rigid_body_chain.hpp: composite rigid bodies, RNE, Cholesky; allocation-free): on the
//   UR5 12.4k instructions per q̈ against 31.9k through KDL's JntToMass + ChainIdSolver_RNE
//   (callgrind, issue 15 item 7); KDL's values stay available
//   (mass_matrix_kdl, bias_kdl) and the tests hold the two to ~1e-12.
// The payload is a point mass at the tool frame (SPEC §1's rule for every arm).
// Joint limits are kept (joint_limits(): position, velocity, effort) for the checks of the
// experiment; damping and friction in the file are ignored (the plant options model friction).
// Not thread-safe: the KDL solvers keep workspaces, so each run owns its own UrdfArm.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "fdcmac/io/config_error.hpp"
#include "fdcmac/model/arm_dynamics.hpp"

namespace fdcmac {

class ChainRegressor;  // model/arm_regressor_chain.hpp

// The bounds of a description, checked before it is parsed (docs/reliability.md).
inline constexpr std::size_t kMaxDescriptionBytes = std::size_t{16} << 20;
inline constexpr std::size_t kMaxDescriptionJoints = 1000;

// A refusal of the chain's `base` or `tip` (no such link, no chain between them, no single
// default tip): key() is "base" or "tip", for a config reader to place the error at that key.
class UrdfChainError : public ConfigError {
 public:
  UrdfChainError(const std::string& message, std::string key) : ConfigError(message), key_(std::move(key)) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

// Which chain of the description's tree (see the top of this file).
struct UrdfChainSelection {
  std::string base;            // link name; empty: the root link
  std::string tip;             // link name; empty: the single leaf of the movable joints
  bool lump_past_tip = false;  // lump the links below the tip into the tip body
};

class UrdfArm final : public ArmDynamics {
 public:
  using Selection = UrdfChainSelection;
  // A movable joint's limits from its <limit> (0 where the file gives none).
  struct JointLimit {
    bool position = false;  // lower/upper apply (revolute, prismatic; not continuous)
    double lower = 0.0, upper = 0.0;  // rad or m
    double velocity = 0.0;            // rad/s or m/s; 0: none given
    double effort = 0.0;              // N·m or N; 0: none given
  };
  // One segment of the chain: its link and the joint above it, the inertia as the chain has it
  // (after lumping), about the COM, in the link frame's axes.
  struct Segment {
    std::string link, joint;
    bool movable = false;
    double mass = 0.0;            // kg
    Eigen::Vector3d com;          // m, link frame
    Eigen::Matrix3d inertia;      // kg·m², about the COM
  };

  // Reads (at most kMaxDescriptionBytes) and converts the file. Throws ConfigError naming the
  // file: it cannot be read, the XML or URDF is malformed (urdfdom's message), a check above
  // fails, the base or tip is not a link (or no tip can be chosen), a joint on the chain is
  // floating or planar, there is no movable joint, or M(0) is not positive definite (a movable
  // joint moves no mass). `gravity`: m/s², base frame (e.g. (0, 0, −9.81)).
  static std::unique_ptr<UrdfArm> from_file(const std::string& path, const Eigen::Vector3d& gravity,
                                             const Selection& selection = {});
  // The same from the text of a description; `source` names it in messages.
  static std::unique_ptr<UrdfArm> from_string(const std::string& xml, const std::string& source,
                                               const Eigen::Vector3d& gravity, const Selection& selection = {});

  ~UrdfArm() override;

  int joints() const override;
  std::string source() const override;
  const std::vector<std::string>& joint_names() const;
  // Per movable joint, in chain order.
  const std::vector<JointLimit>& joint_limits() const;
  // The chain's segments from the first link below the base to the tip; the base and tip links.
  std::vector<Segment> segments() const;
  const std::string& base_link() const;
  const std::string& tip_link() const;
  // Links of the description that are not on the chain (nor lumped into it), with their mass.
  const std::vector<std::pair<std::string, double>>& ignored_links() const;

  MatX mass_matrix(const VecX& q) const override;
  VecX coriolis_centrifugal(const VecX& q, const VecX& dq) const override;
  VecX gravity(const VecX& q) const override;
  // V + G in one recursive Newton–Euler pass (RigidBodyChain::bias at q̈ = 0).
  VecX bias(const VecX& q, const VecX& dq) const override;

  // KDL's own M (ChainDynParam::JntToMass) and V + G (ChainIdSolver_RNE at q̈ = 0), for checks.
  MatX mass_matrix_kdl(const VecX& q) const;
  VecX bias_kdl(const VecX& q, const VecX& dq) const;

  void mass_matrix_into(const Eigen::Ref<const VecX>& q, Eigen::Ref<MatX> m) const override;
  void bias_into(const Eigen::Ref<const VecX>& q, const Eigen::Ref<const VecX>& dq, Eigen::Ref<VecX> out) const override;
  void forward_dynamics_into(const Eigen::Ref<const VecX>& q, const Eigen::Ref<const VecX>& dq,
                             const Eigen::Ref<const VecX>& tau, Eigen::Ref<VecX> ddq) const override;
  Eigen::Vector3d tool_position(const Eigen::Ref<const VecX>& q) const override;
  // M(q)⁻¹ from the Cholesky factor of M(q) the forward dynamics at q use (RigidBodyChain), into
  // the caller's n×n: nothing allocated, and at a q the plant or a previous call has placed, no
  // second factorisation.
  void inverse_mass_matrix_into(const Eigen::Ref<const VecX>& q, Eigen::Ref<MatX> out) const override;
  // τ = M(q) q̈ + V(q, q̇) + G(q) in one RNE pass (RigidBodyChain::inverse_dynamics), sized by the
  // caller: what a computed-torque law's M̂ a + V̂ + Ĝ costs without forming M.
  void inverse_dynamics_into(const Eigen::Ref<const VecX>& q, const Eigen::Ref<const VecX>& dq, const Eigen::Ref<const VecX>& ddq,
                             Eigen::Ref<VecX> out) const;
  // The model operation the computed-torque law calls (ArmDynamics::inverse_dynamics): the RNE
  // pass above instead of forming M and multiplying.
  VecX inverse_dynamics(const VecX& q, const VecX& dq, const VecX& a) const override {
    VecX out(q.size());
    inverse_dynamics_into(q, dq, a, out);
    return out;
  }

  Eigen::Isometry3d tool_pose(const VecX& q) const override;
  MatX jacobian(const VecX& q) const override;
  VecX jacobian_dot_times_dq(const VecX& q, const VecX& dq) const override;

  // U(q) = −Σ m_i g · c_i(q) over every link's centre of mass c_i (payload included): the
  // potential whose gradient is G, for energy checks.
  double potential_energy(const VecX& q) const;

  std::unique_ptr<ArmDynamics> with_payload(double kg) const override;
  // The same chain with each segment's mass, centre of mass and inertia about it replaced by
  // those of `segments` (one per entry of segments(), in its order; names and `movable` are not
  // read): a model perturbation's hook (arm_perturbation.hpp; model/urdf_arm_segments.cpp).
  // Throws std::invalid_argument for another count, a non-finite or negative mass or a
  // non-finite inertia.
  std::unique_ptr<UrdfArm> with_segments(const std::vector<Segment>& segments) const;
  // joint_limits()' velocities.
  VecX velocity_limits() const override;

  // The dynamics written linear in the inertial parameters (model/arm_regressor_chain.hpp, for
  // the adaptive laws on n joints): regressor() by the Newton–Euler recursion, regressor_kdl() by
  // KDL's RNE column by column, the recursion's oracle in the tests.
  ChainRegressor regressor() const;
  ChainRegressor regressor_kdl() const;

  struct Impl;

 private:
  explicit UrdfArm(std::unique_ptr<Impl> impl);
  ChainRegressor make_regressor(bool kdl) const;
  std::unique_ptr<Impl> impl_;
};

}  // namespace fdcmac
