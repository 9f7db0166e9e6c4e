// PlantT's definitions (model/plant.hpp), included only by the two translation units that
// instantiate it: plant_two_link.cpp (PlantT<Arm>) and plant_serial.cpp (PlantT<ArmDynamics>).
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "fdcmac/model/friction.hpp"
#include "fdcmac/model/plant.hpp"
#include "fdcmac/model/rk4.hpp"

namespace fdcmac {
namespace plant_detail {

template <class Vec>
std::string entries(const Vec& v) {
  std::vector<double> items(v.data(), v.data() + v.size());
  return fmt::format("[{}]", fmt::join(items, ", "));
}

// The options on an arm of `joints` joints: defaults are resized to it, set per-joint values
// must have that length; every value in range.
template <class Vec>
PlantOptionsT<Vec> checked(const PlantOptionsT<Vec>& given, int joints) {
  const PlantOptionsT<Vec> o = given.any() ? given : given.resized_to(joints);
  if (o.joints() != joints) {
    throw std::invalid_argument(fmt::format("Plant: the options have {} joints, the arm has {}", o.joints(), joints));
  }
  auto per_joint = [joints](const Vec& v, const char* what) {
    if (v.size() != joints) throw std::invalid_argument(fmt::format("Plant: {} has {} entries, the arm {} joints", what, v.size(), joints));
  };
  auto non_negative = [&](const Vec& v, const char* what) {
    per_joint(v, what);
    if (!v.allFinite() || (v.array() < 0.0).any()) {
      throw std::invalid_argument(fmt::format("Plant: {} must be finite and >= 0, got {}", what, entries(v)));
    }
  };
  non_negative(o.friction.viscous, "friction.viscous");
  non_negative(o.friction.coulomb, "friction.coulomb");
  non_negative(o.sensor_noise.q_std, "sensor_noise.q_std");
  non_negative(o.sensor_noise.dq_std, "sensor_noise.dq_std");
  for (const Vec* v : {&o.disturbance.torque, &o.disturbance.amplitude, &o.disturbance.phase}) per_joint(*v, "disturbance");
  non_negative(o.disturbance.std_dev, "disturbance.std");
  if (!(o.friction.smoothing >= 0.0) || !std::isfinite(o.friction.smoothing)) {
    throw std::invalid_argument("Plant: friction.smoothing must be finite and >= 0");
  }
  per_joint(o.torque_limit, "torque_limit");
  if ((o.torque_limit.array().isNaN()).any() || (o.torque_limit.array() <= 0.0).any()) {
    throw std::invalid_argument("Plant: torque_limit must be > 0 (infinite = no limit)");
  }
  const PayloadSchedule& s = o.payload_schedule;
  if (!(s.mass >= 0.0) || !std::isfinite(s.mass) || !(s.pick_at >= 0.0 && s.pick_at < 1.0) ||
      !(s.drop_at >= 0.0 && s.drop_at < 1.0) || s.from_iteration < 1) {
    throw std::invalid_argument("Plant: payload_schedule needs mass >= 0, pick_at and drop_at in [0, 1), from_iteration >= 1");
  }
  return o;
}

template <class State>
constexpr bool kDynamic = State::SizeAtCompileTime == Eigen::Dynamic;

// τ − τ_f(q̇) + d(t): the held torque with the options' terms at time t and joint rates dq
// (the state derivative's and each RK4 stage's torque on the two-link arm).
template <class Vec, class Options, class Disturbance>
Vec with_option_terms(const Options& o, const Disturbance& disturbance, double t, const double* dq, Vec tau) {
  if (o.friction.enabled()) {
    for (Eigen::Index j = 0; j < tau.size(); ++j) tau(j) -= friction_torque(o.friction, dq[j], j);
  }
  if (o.disturbance.enabled()) tau += disturbance(t);
  return tau;
}

}  // namespace plant_detail

template <class Model>
PlantT<Model>::PlantT(typename Ops::Argument arm, const Options& options)
    : arm_(Ops::hold(std::move(arm))),
      joints_(Ops::joints(arm_)),
      options_(plant_detail::checked(options, joints_)),
      carrying_arm_(Ops::with_payload(arm_, options_.payload_schedule.mass)),
      disturbance_(options_.disturbance),
      noise_(options_.sensor_noise.seed, options_.sensor_noise.enabled()),
      time_varying_(options_.friction.enabled() || options_.disturbance.enabled()),
      noisy_(options_.sensor_noise.enabled()) {
  if constexpr (plant_detail::kDynamic<State>) {
    for (State* w : {&ws_.k1, &ws_.k2, &ws_.k3, &ws_.k4, &ws_.stage}) w->resize(2 * joints_);
    ws_.tau.resize(joints_);
  }
}

template <class Model>
void PlantT<Model>::add_sensor_noise(Vec& q_measured, Vec& dq_measured) {
  // Always 2n draws in a fixed order (q then q̇, joint by joint), so the sequence does not
  // depend on which stds are zero.
  for (int j = 0; j < joints_; ++j) q_measured(j) += options_.sensor_noise.q_std(j) * noise_.normal();
  for (int j = 0; j < joints_; ++j) dq_measured(j) += options_.sensor_noise.dq_std(j) * noise_.normal();
}

template <class Model>
void PlantT<Model>::derivative_into(double t, const State& x, const Vec& tau_applied, State& dx) const {
  if constexpr (plant_detail::kDynamic<State>) {
    const Eigen::Index n = joints_;
    dx.head(n) = x.tail(n);
    if (!time_varying_) {
      arm().forward_dynamics_into(x.head(n), x.tail(n), tau_applied, dx.tail(n));
      return;
    }
    VecX& tau = ws_.tau;
    tau = tau_applied;
    if (options_.friction.enabled()) {
      for (Eigen::Index j = 0; j < n; ++j) tau(j) -= friction_torque(options_.friction, x(n + j), j);
    }
    if (options_.disturbance.enabled()) disturbance_.add_to(t, tau);  // no allocation per stage
    arm().forward_dynamics_into(x.head(n), x.tail(n), tau, dx.tail(n));
  } else {
    dx = state_derivative(t, x, tau_applied);
  }
}

template <class Model>
typename PlantT<Model>::State PlantT<Model>::state_derivative(double t, const State& x, const Vec& tau_applied) const {
  if constexpr (plant_detail::kDynamic<State>) {
    State dx(x.size());
    derivative_into(t, x, tau_applied, dx);
    return dx;
  } else {
    constexpr int n = ArmTraits<Model>::kJoints;
    if (!time_varying_) return arm().state_derivative(x, tau_applied);
    return arm().state_derivative(x, plant_detail::with_option_terms(options_, disturbance_, t, x.data() + n, tau_applied));
  }
}

template <class Model>
typename PlantT<Model>::State PlantT<Model>::step(double t, const State& x, double dt, const Vec& tau_applied) const {
  if constexpr (plant_detail::kDynamic<State>) {
    State next = x;
    step_in_place(t, next, dt, tau_applied);
    return next;
  } else {
    // One sincos of the step's elbow angle serves the four stages (sincos_near: the angle-sum
    // identities over the stage's offset), RK4 written out on the two-link model's scalars
    // (PlantModel<Arm>::rk4_step). The thesis's plant is autonomous over the step: the held τ.
    const Model& a = arm();
    if (!time_varying_) return Ops::rk4_step(a, x, dt, [&tau_applied](int, const double*) { return tau_applied; });
    // τ − τ_f(q̇ of the stage) + d(time of the stage), as state_derivative adds them.
    const double stage_time[4] = {t, t + 0.5 * dt, t + 0.5 * dt, t + dt};
    return Ops::rk4_step(a, x, dt, [&](int stage, const double* s) {
      return plant_detail::with_option_terms(options_, disturbance_, stage_time[stage], s + ArmTraits<Model>::kJoints, tau_applied);
    });
  }
}

// A dynamic state: rk4_step (model/rk4.hpp) term by term in the workspaces, k1 = f(t, x),
// k2 = f(t + dt/2, x + dt/2 k1), k3 = f(t + dt/2, x + dt/2 k2), k4 = f(t + dt, x + dt k3),
// x ← x + dt/6 (k1 + 2 k2 + 2 k3 + k4).
template <class Model>
void PlantT<Model>::step_in_place(double t, State& x, double dt, const Vec& tau_applied) const {
  if constexpr (plant_detail::kDynamic<State>) {
    const double half = 0.5 * dt;
    derivative_into(t, x, tau_applied, ws_.k1);
    ws_.stage = x + half * ws_.k1;
    derivative_into(t + half, ws_.stage, tau_applied, ws_.k2);
    ws_.stage = x + half * ws_.k2;
    derivative_into(t + half, ws_.stage, tau_applied, ws_.k3);
    ws_.stage = x + dt * ws_.k3;
    derivative_into(t + dt, ws_.stage, tau_applied, ws_.k4);
    x += (dt / 6.0) * (ws_.k1 + 2.0 * ws_.k2 + 2.0 * ws_.k3 + ws_.k4);
  } else {
    x = step(t, x, dt, tau_applied);
  }
}

}  // namespace fdcmac
