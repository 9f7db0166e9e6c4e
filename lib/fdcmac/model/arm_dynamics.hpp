// The seam for an n-joint serial arm (issue 15): the rigid-body model every n-joint plant,
// reference and controller works through, with dynamic-size Eigen types. The two-link closed
// form (arm.hpp) stays the fixed-size fast path of the thesis runs; an adapter exposes it through
// this interface too, so the n-joint code is checked against it. SI units, radians; the tool
// frame is the last segment's tip.
//   M(q) q̈ + V(q, q̇) + G(q) = τ        (SPEC §1, with G = 0 without gravity)
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "fdcmac/model/types.hpp"

namespace fdcmac {

class ArmDynamics {
 public:
  virtual ~ArmDynamics() = default;

  virtual int joints() const = 0;
  // Where the model came from, for messages ("two-link closed form", a file path, ...).
  virtual std::string source() const = 0;

  virtual MatX mass_matrix(const VecX& q) const = 0;                  // kg·m² (symmetric, PD)
  virtual VecX coriolis_centrifugal(const VecX& q, const VecX& dq) const = 0;  // V(q, q̇), N·m
  virtual VecX gravity(const VecX& q) const = 0;                      // G(q), N·m
  // V + G in one call (what controllers and the plant use); implementations may fuse them.
  virtual VecX bias(const VecX& q, const VecX& dq) const { return coriolis_centrifugal(q, dq) + gravity(q); }

  // The model operations the generic laws (control/*, one template on the model type) call by
  // the same names as the closed form's (arm.hpp): Arm::has_gravity, inverse_dynamics,
  // inverse_mass_matrix. The defaults go through the virtuals above; implementations may
  // override them with faster forms of the same values.
  // Whether G may be non-zero. The default says yes: a law that adds Ĝ only when the model has
  // gravity (PD's compensation) then always adds it, which is right for any arm.
  virtual bool has_gravity() const { return true; }
  // τ = M(q) a + V(q, q̇) + G(q) (the computed-torque law's M̂ a + bias), N·m.
  virtual VecX inverse_dynamics(const VecX& q, const VecX& dq, const VecX& a) const {
    return mass_matrix(q) * a + bias(q, dq);
  }
  // M(q)⁻¹ (Cholesky of the symmetric, positive definite M), 1/(kg·m²); `out` sized n×n by the caller.
  virtual void inverse_mass_matrix_into(const Eigen::Ref<const VecX>& q, Eigen::Ref<MatX> out) const {
    const Eigen::LLT<MatX> llt(mass_matrix(q));
    out = llt.solve(MatX::Identity(llt.rows(), llt.cols()));
  }
  MatX inverse_mass_matrix(const VecX& q) const {
    MatX out(joints(), joints());
    inverse_mass_matrix_into(q, out);
    return out;
  }

  virtual Eigen::Isometry3d tool_pose(const VecX& q) const = 0;      // base → tool, m
  // Geometric Jacobian of the tool frame in the base frame: rows vx vy vz ωx ωy ωz.
  virtual MatX jacobian(const VecX& q) const = 0;
  // J̇(q, q̇) q̇ in the same rows (the acceleration bias of a task-space reference).
  virtual VecX jacobian_dot_times_dq(const VecX& q, const VecX& dq) const = 0;

  // Allocation-free forms for per-step code (issue 15 item 7): the outputs are sized by the
  // caller (n, n×n); the defaults go through the forms above, implementations override them.
  virtual void mass_matrix_into(const Eigen::Ref<const VecX>& q, Eigen::Ref<MatX> m) const { m = mass_matrix(q); }
  virtual void bias_into(const Eigen::Ref<const VecX>& q, const Eigen::Ref<const VecX>& dq, Eigen::Ref<VecX> out) const {
    out = bias(q, dq);
  }
  // q̈ = M⁻¹ (τ − V − G) (Cholesky).
  virtual void forward_dynamics_into(const Eigen::Ref<const VecX>& q, const Eigen::Ref<const VecX>& dq,
                                     const Eigen::Ref<const VecX>& tau, Eigen::Ref<VecX> ddq) const {
    ddq = mass_matrix(q).llt().solve(tau - bias(q, dq));
  }
  // The tool frame's origin in the base frame, m (tool_pose's translation).
  virtual Eigen::Vector3d tool_position(const Eigen::Ref<const VecX>& q) const { return tool_pose(q).translation(); }

  // The same arm with a point mass `kg` at the tool frame (SPEC §1's payload rule).
  virtual std::unique_ptr<ArmDynamics> with_payload(double kg) const = 0;
  // Each joint's velocity limit as its description gives it (rad/s or m/s; 0: none given), or
  // empty for an arm without a description (sim/velocity_limit_columns.hpp reports against it).
  virtual VecX velocity_limits() const { return VecX(); }
};

// A control law's own model (the generic laws of control/, one template on the model type): a
// concrete model type (the closed-form Arm) is held by value, so its inline arithmetic stays
// inline; the seam ArmDynamics through an owning pointer (the solvers keep workspaces).
template <class Model>
class OwnedModel {
 public:
  OwnedModel(Model model) : model_(std::move(model)) {}  // NOLINT: implicit, as the laws take `Arm(...)`
  const Model& operator*() const { return model_; }
  const Model* operator->() const { return &model_; }

 private:
  Model model_;
};

template <>
class OwnedModel<ArmDynamics> {
 public:
  // Throws std::invalid_argument for a null model.
  template <class Derived>
  OwnedModel(std::unique_ptr<Derived> model) : model_(std::move(model)) {  // NOLINT: implicit
    if (!model_) throw std::invalid_argument("OwnedModel: no model");
  }
  const ArmDynamics& operator*() const { return *model_; }
  const ArmDynamics* operator->() const { return model_.get(); }

 private:
  std::unique_ptr<const ArmDynamics> model_;
};

}  // namespace fdcmac
