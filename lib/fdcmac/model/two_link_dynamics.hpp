// TwoLinkDynamics: the two-link closed form (arm.hpp, arm_kinematics.hpp) behind the n-joint
// seam ArmDynamics, so n-joint code (plant, references, controllers) runs on the thesis arm and
// is checked against it. Planar: both joints rotate about the base z axis, the plane of motion is
// x–y, gravity (if any) along −y; the tool frame sits at the tip of link 2 with its x axis along
// link 2, rotated by q1 + q2 about z.
//   p = [L1 c1 + L2 c12, L1 s1 + L2 s12, 0],   ω = (q̇1 + q̇2) ẑ
//   J = [[J_p (2×2)], [0 0], [0 0], [0 0], [1 1]]           (rows vx vy vz ωx ωy ωz)
//   J̇q̇ = [J̇_p q̇, 0, 0, 0, 0]                               (ω̇'s bias is zero: ω is linear in q̇)
// The fixed-size Arm stays the fast path of the two-link runs; this adapter copies its values
// into dynamic-size vectors, nothing else.
#pragma once

#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/arm_dynamics.hpp"

namespace fdcmac {

class TwoLinkDynamics final : public ArmDynamics {
 public:
  // Throws std::invalid_argument as Arm does for a bad parameter.
  explicit TwoLinkDynamics(const ArmParams& params);

  const Arm& arm() const { return arm_; }

  int joints() const override { return 2; }
  std::string source() const override { return "two-link closed form"; }

  MatX mass_matrix(const VecX& q) const override;
  VecX coriolis_centrifugal(const VecX& q, const VecX& dq) const override;
  VecX gravity(const VecX& q) const override;
  VecX bias(const VecX& q, const VecX& dq) const override;
  // The same values without allocating (the forward dynamics keeps the default Cholesky solve).
  void mass_matrix_into(const Eigen::Ref<const VecX>& q, Eigen::Ref<MatX> m) const override;
  void bias_into(const Eigen::Ref<const VecX>& q, const Eigen::Ref<const VecX>& dq, Eigen::Ref<VecX> out) const override;
  // The closed form's: G only with gravity, M a + V + G and the adjugate M⁻¹ (arm.hpp).
  bool has_gravity() const override { return arm_.has_gravity(); }
  VecX inverse_dynamics(const VecX& q, const VecX& dq, const VecX& a) const override;
  void inverse_mass_matrix_into(const Eigen::Ref<const VecX>& q, Eigen::Ref<MatX> out) const override;

  Eigen::Isometry3d tool_pose(const VecX& q) const override;
  MatX jacobian(const VecX& q) const override;
  VecX jacobian_dot_times_dq(const VecX& q, const VecX& dq) const override;

  // The payload adds to m2 (SPEC §1: a point mass at the tip of link 2).
  std::unique_ptr<ArmDynamics> with_payload(double kg) const override;

 private:
  Arm arm_;
};

}  // namespace fdcmac
