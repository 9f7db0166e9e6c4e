#include "fdcmac/model/plant.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/model/friction.hpp"
#include "fdcmac/model/rk4.hpp"

namespace fdcmac {
namespace {

ArmParams with_payload(ArmParams p, double mass) {
  p.m2 += mass;
  return p;
}

const PlantOptions& checked(const PlantOptions& o) {
  auto non_negative = [](const Vec2& v, const char* what) {
    if (!v.allFinite() || (v.array() < 0.0).any()) {
      throw std::invalid_argument(fmt::format("Plant: {} must be finite and >= 0, got [{}, {}]", what, v(0), v(1)));
    }
  };
  non_negative(o.friction.viscous, "friction.viscous");
  non_negative(o.friction.coulomb, "friction.coulomb");
  non_negative(o.sensor_noise.q_std, "sensor_noise.q_std");
  non_negative(o.sensor_noise.dq_std, "sensor_noise.dq_std");
  if (!(o.friction.smoothing >= 0.0) || !std::isfinite(o.friction.smoothing)) {
    throw std::invalid_argument("Plant: friction.smoothing must be finite and >= 0");
  }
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

}  // namespace

Plant::Plant(const ArmParams& arm, const PlantOptions& options)
    : options_(checked(options)),
      arm_(arm),
      carrying_arm_(with_payload(arm, options.payload_schedule.mass)),
      disturbance_(options.disturbance),
      noise_(options.sensor_noise.seed),
      time_varying_(options.friction.enabled() || options.disturbance.enabled()) {}

void Plant::measure(const Vec2& q, const Vec2& dq, Vec2& q_measured, Vec2& dq_measured) {
  q_measured = q;
  dq_measured = dq;
  if (!options_.sensor_noise.enabled()) return;
  // Always four draws in a fixed order, so the sequence does not depend on which stds are zero.
  for (int j = 0; j < 2; ++j) q_measured(j) += options_.sensor_noise.q_std(j) * noise_.normal();
  for (int j = 0; j < 2; ++j) dq_measured(j) += options_.sensor_noise.dq_std(j) * noise_.normal();
}

Vec4 Plant::state_derivative(double t, const Vec4& x, const Vec2& tau_applied) const {
  if (!time_varying_) return arm().state_derivative(x, tau_applied);
  Vec2 tau = tau_applied;
  if (options_.friction.enabled()) tau -= friction_torque(options_.friction, x.tail<2>());
  if (options_.disturbance.enabled()) tau += disturbance_(t);
  return arm().state_derivative(x, tau);
}

Vec4 Plant::step(double t, const Vec4& x, double dt, const Vec2& tau_applied) const {
  const Arm& a = arm();
  if (!time_varying_) {
    // The thesis's plant: autonomous over the step.
    return rk4_step(x, dt, [&a, &tau_applied](const Vec4& s) { return a.state_derivative(s, tau_applied); });
  }
  return rk4_step(t, x, dt, [this, &tau_applied](double ts, const Vec4& s) { return state_derivative(ts, s, tau_applied); });
}

double Plant::energy(const Vec4& x) const {
  const Vec2 q = x.head<2>();
  return arm().kinetic_energy(q, x.tail<2>()) + arm().potential_energy(q);
}

}  // namespace fdcmac
