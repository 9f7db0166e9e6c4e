// What the simulated plant adds to the thesis's arm (issue 7, docs/config.md `plant.*`): friction,
// an external disturbance torque, sensor noise, torque saturation and a payload schedule. Gravity
// is a property of the arm itself (ArmParams::gravity). Every option defaults off, and with all
// of them off the plant is exactly the thesis's horizontal arm.
#pragma once

#include <cstdint>
#include <limits>
#include <string>

#include "fdcmac/model/types.hpp"

namespace fdcmac {

// τ_f(q̇) = B q̇ + F_c sgn(q̇), per joint; sgn is replaced by tanh(q̇ / smoothing) when
// smoothing > 0, so the right-hand side stays smooth and RK4 keeps its order.
struct FrictionParams {
  Vec2 viscous = Vec2::Zero();  // B, N·m·s/rad
  Vec2 coulomb = Vec2::Zero();  // F_c, N·m
  double smoothing = 0.0;       // rad/s; 0 = the exact (discontinuous) sign
  bool enabled() const { return !viscous.isZero(0.0) || !coulomb.isZero(0.0); }
};

// d(t), added to the applied torque: M q̈ + V + G + τ_f = sat(τ) + d(t).
struct DisturbanceParams {
  enum class Type { none, constant, sinusoid, random };
  Type type = Type::none;
  Vec2 torque = Vec2::Zero();     // constant: d = torque, N·m
  Vec2 amplitude = Vec2::Zero();  // sinusoid: d_j = amplitude_j sin(2π f t + phase_j), N·m
  double frequency = 1.0;         // Hz
  Vec2 phase = Vec2::Zero();      // rad
  Vec2 std_dev = Vec2::Zero();    // random: standard deviation per joint, N·m
  double bandwidth = 2.0;         // Hz, highest frequency of the random torque
  int components = 32;            // sinusoids summed per joint (random)
  std::uint64_t seed = 1;
  bool enabled() const { return type != Type::none; }
};

// Gaussian noise added to the q, q̇ the controller measures (the recorder scores the true state).
struct SensorNoiseParams {
  Vec2 q_std = Vec2::Zero();   // rad
  Vec2 dq_std = Vec2::Zero();  // rad/s
  std::uint64_t seed = 1;
  bool enabled() const { return !q_std.isZero(0.0) || !dq_std.isZero(0.0); }
};

// A mass carried at the end effector (added to m2) from lap fraction pick_at to drop_at of
// every lap from `from_iteration` on; drop_at < pick_at wraps through the lap's start.
struct PayloadSchedule {
  double mass = 0.0;      // kg
  double pick_at = 0.25;  // fraction of the lap in [0, 1)
  double drop_at = 0.75;  // fraction of the lap in [0, 1)
  int from_iteration = 1;
  bool enabled() const { return mass > 0.0; }
  // Carried during plant step `step_in_lap` of `lap_steps` in (1-based) lap `iteration`?
  bool carried(int iteration, std::int64_t step_in_lap, std::int64_t lap_steps) const {
    if (!enabled() || iteration < from_iteration) return false;
    const double s = static_cast<double>(step_in_lap) / static_cast<double>(lap_steps);
    return pick_at <= drop_at ? (s >= pick_at && s < drop_at) : (s >= pick_at || s < drop_at);
  }
};

struct PlantOptions {
  FrictionParams friction;
  DisturbanceParams disturbance;
  SensorNoiseParams sensor_noise;
  Vec2 torque_limit = Vec2::Constant(std::numeric_limits<double>::infinity());  // N·m, per joint
  PayloadSchedule payload_schedule;

  bool saturates() const { return std::isfinite(torque_limit(0)) || std::isfinite(torque_limit(1)); }
  bool any() const {
    return friction.enabled() || disturbance.enabled() || sensor_noise.enabled() || saturates() ||
           payload_schedule.enabled();
  }
};

const char* to_string(DisturbanceParams::Type type);

}  // namespace fdcmac
