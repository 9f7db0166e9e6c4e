// PlantN: the simulated n-joint arm (issue 15) — an ArmDynamics (payload already included by
// the caller: ArmDynamics::with_payload) integrated with RK4, the torque held over the step:
//   ẋ = [q̇; M(q)⁻¹ (τ − V(q, q̇) − G(q))],   x = [q; q̇]
// M⁻¹ is applied through a Cholesky factorisation (M is symmetric positive definite), by the
// arm's allocation-free ArmDynamics::forward_dynamics_into; the RK4 stages live in workspaces
// (step_in_place allocates nothing), so a PlantN is not thread-safe (each run owns its own).
// Not yet carried over from the two-link Plant: friction, disturbance, sensor noise, torque
// saturation and the scheduled payload (the config refuses them with a description).
#pragma once

#include <memory>

#include "fdcmac/model/arm_dynamics.hpp"

namespace fdcmac {

class PlantN {
 public:
  explicit PlantN(std::unique_ptr<ArmDynamics> arm);

  const ArmDynamics& arm() const { return *arm_; }
  int joints() const { return arm_->joints(); }

  // q̈ = M⁻¹ (τ − V − G).
  VecX forward_dynamics(const VecX& q, const VecX& dq, const VecX& tau) const;
  // ẋ for x = [q; q̇] under τ.
  VecX state_derivative(const VecX& x, const VecX& tau) const;
  // One RK4 step of dt with τ held (zero-order hold): rk4_step's arithmetic (model/rk4.hpp).
  VecX step(const VecX& x, double dt, const VecX& tau) const;
  // The same step on x itself, without allocating.
  void step_in_place(VecX& x, double dt, const VecX& tau) const;
  // T = ½ q̇ᵀ M q̇.
  double kinetic_energy(const VecX& x) const;

 private:
  void derivative_into(const VecX& x, const VecX& tau, VecX& dx) const;

  std::unique_ptr<ArmDynamics> arm_;
  mutable VecX k1_, k2_, k3_, k4_, stage_;  // RK4 workspaces (2n)
};

}  // namespace fdcmac
