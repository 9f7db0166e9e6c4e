// PlantN: RK4 on ẋ = [q̇; M⁻¹(τ − V − G)] for an n-joint ArmDynamics.
#include "fdcmac/model/plant_n.hpp"

#include <stdexcept>
#include <utility>

#include <Eigen/Cholesky>


namespace fdcmac {

PlantN::PlantN(std::unique_ptr<ArmDynamics> arm) : arm_(std::move(arm)) {
  if (!arm_) throw std::invalid_argument("PlantN: no arm");
  const Eigen::Index n2 = 2 * arm_->joints();
  k1_.resize(n2);
  k2_.resize(n2);
  k3_.resize(n2);
  k4_.resize(n2);
  stage_.resize(n2);
}

VecX PlantN::forward_dynamics(const VecX& q, const VecX& dq, const VecX& tau) const {
  VecX ddq(arm_->joints());
  arm_->forward_dynamics_into(q, dq, tau, ddq);
  return ddq;
}

void PlantN::derivative_into(const VecX& x, const VecX& tau, VecX& dx) const {
  const Eigen::Index n = arm_->joints();
  if (x.size() != 2 * n) throw std::invalid_argument("PlantN: the state must have 2n entries");
  dx.head(n) = x.tail(n);
  arm_->forward_dynamics_into(x.head(n), x.tail(n), tau, dx.tail(n));
}

VecX PlantN::state_derivative(const VecX& x, const VecX& tau) const {
  VecX dx(x.size());
  derivative_into(x, tau, dx);
  return dx;
}

VecX PlantN::step(const VecX& x, double dt, const VecX& tau) const {
  VecX next = x;
  step_in_place(next, dt, tau);
  return next;
}

// rk4_step (model/rk4.hpp) term by term: k1 = f(x), k2 = f(x + dt/2 k1), k3 = f(x + dt/2 k2),
// k4 = f(x + dt k3), x ← x + dt/6 (k1 + 2 k2 + 2 k3 + k4).
void PlantN::step_in_place(VecX& x, double dt, const VecX& tau) const {
  const double half = 0.5 * dt;
  derivative_into(x, tau, k1_);
  stage_ = x + half * k1_;
  derivative_into(stage_, tau, k2_);
  stage_ = x + half * k2_;
  derivative_into(stage_, tau, k3_);
  stage_ = x + dt * k3_;
  derivative_into(stage_, tau, k4_);
  x += (dt / 6.0) * (k1_ + 2.0 * k2_ + 2.0 * k3_ + k4_);
}

double PlantN::kinetic_energy(const VecX& x) const {
  const Eigen::Index n = arm_->joints();
  const VecX dq = x.tail(n);
  return 0.5 * dq.dot(arm_->mass_matrix(x.head(n)) * dq);
}

}  // namespace fdcmac
