// A chain of constant dynamics for the tests of the n-joint algebra (the forward CMAC, the
// forward-model score): a constant SPD mass matrix M and a constant bias V + G (no gravity
// term of its own), so M⁻¹ and −M⁻¹(V + G) are known in closed form.
#pragma once

#include <memory>
#include <string>
#include <utility>

#include "fdcmac/model/arm_dynamics.hpp"

namespace fdcmac::test {

class ConstantArm final : public ArmDynamics {
 public:
  ConstantArm(MatX m, VecX bias) : m_(std::move(m)), bias_(std::move(bias)) {}
  int joints() const override { return static_cast<int>(bias_.size()); }
  std::string source() const override { return "constant test arm"; }
  MatX mass_matrix(const VecX&) const override { return m_; }
  VecX coriolis_centrifugal(const VecX&, const VecX&) const override { return bias_; }
  VecX gravity(const VecX&) const override { return VecX::Zero(bias_.size()); }
  Eigen::Isometry3d tool_pose(const VecX&) const override { return Eigen::Isometry3d::Identity(); }
  MatX jacobian(const VecX&) const override { return MatX::Zero(6, bias_.size()); }
  VecX jacobian_dot_times_dq(const VecX&, const VecX&) const override { return VecX::Zero(6); }
  std::unique_ptr<ArmDynamics> with_payload(double) const override { return std::make_unique<ConstantArm>(m_, bias_); }

 private:
  MatX m_;
  VecX bias_;
};

}  // namespace fdcmac::test
