// PlantN: RK4 on ẋ = [q̇; M⁻¹(τ − V − G)] for an n-joint ArmDynamics.
#include "fdcmac/model/plant_n.hpp"

#include <stdexcept>
#include <utility>

#include <Eigen/Cholesky>

#include "fdcmac/model/rk4.hpp"

namespace fdcmac {

PlantN::PlantN(std::unique_ptr<ArmDynamics> arm) : arm_(std::move(arm)) {
  if (!arm_) throw std::invalid_argument("PlantN: no arm");
}

VecX PlantN::forward_dynamics(const VecX& q, const VecX& dq, const VecX& tau) const {
  return arm_->mass_matrix(q).llt().solve(tau - arm_->bias(q, dq));
}

VecX PlantN::state_derivative(const VecX& x, const VecX& tau) const {
  const Eigen::Index n = arm_->joints();
  VecX dx(2 * n);
  dx.head(n) = x.tail(n);
  dx.tail(n) = forward_dynamics(x.head(n), x.tail(n), tau);
  return dx;
}

VecX PlantN::step(const VecX& x, double dt, const VecX& tau) const {
  return rk4_step(x, dt, [this, &tau](const VecX& s) { return state_derivative(s, tau); });
}

double PlantN::kinetic_energy(const VecX& x) const {
  const Eigen::Index n = arm_->joints();
  const VecX dq = x.tail(n);
  return 0.5 * dq.dot(arm_->mass_matrix(x.head(n)) * dq);
}

}  // namespace fdcmac
