// What the simulated plant adds to the thesis's arm (issue 7, docs/config.md `plant.*`): friction,
// an external disturbance torque, sensor noise, torque saturation and a payload schedule. Gravity
// is a property of the arm itself (ArmParams::gravity). Every option defaults off, and with all
// of them off the plant is exactly the thesis's horizontal arm.
//
// Every per-joint value has the arm model's vector type (model/arm_model.hpp): PlantOptions
// (Vec2) on the two-link arm, PlantOptionsT<VecX> (VecX, one entry per joint) on a chain; the config
// holds PlantOptionsT<VecX> sized to the arm's joint count (resized_to) and converts with
// plant_options_as. The defaults are the two-link arm's (two entries).
#pragma once

#include <cmath>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <string>

#include "fdcmac/model/arm_model.hpp"
#include "fdcmac/model/types.hpp"

namespace fdcmac {

// τ_f(q̇) = B q̇ + F_c sgn(q̇), per joint; sgn is replaced by tanh(q̇ / smoothing) when
// smoothing > 0, so the right-hand side stays smooth and RK4 keeps its order.
template <class Vec>
struct FrictionParamsT {
  Vec viscous = zero_joints<Vec>(2);  // B, N·m·s/rad
  Vec coulomb = zero_joints<Vec>(2);  // F_c, N·m
  double smoothing = 0.0;       // rad/s; 0 = the exact (discontinuous) sign
  bool enabled() const { return !viscous.isZero(0.0) || !coulomb.isZero(0.0); }
};

// d(t), added to the applied torque: M q̈ + V + G + τ_f = sat(τ) + d(t).
enum class DisturbanceType { none, constant, sinusoid, random };

template <class Vec>
struct DisturbanceParamsT {
  using Type = DisturbanceType;
  Type type = Type::none;
  Vec torque = zero_joints<Vec>(2);     // constant: d = torque, N·m
  Vec amplitude = zero_joints<Vec>(2);  // sinusoid: d_j = amplitude_j sin(2π f t + phase_j), N·m
  double frequency = 1.0;               // Hz
  Vec phase = zero_joints<Vec>(2);      // rad
  Vec std_dev = zero_joints<Vec>(2);    // random: standard deviation per joint, N·m
  double bandwidth = 2.0;         // Hz, highest frequency of the random torque
  int components = 32;            // sinusoids summed per joint (random)
  std::uint64_t seed = 1;
  bool enabled() const { return type != Type::none; }
};

// Gaussian noise added to the q, q̇ the controller measures (the recorder scores the true state).
template <class Vec>
struct SensorNoiseParamsT {
  Vec q_std = zero_joints<Vec>(2);   // rad
  Vec dq_std = zero_joints<Vec>(2);  // rad/s
  std::uint64_t seed = 1;
  bool enabled() const { return !q_std.isZero(0.0) || !dq_std.isZero(0.0); }
};

// A mass carried at the end effector (added to m2; on a chain a point mass at the tool frame,
// ArmDynamics::with_payload) from lap fraction pick_at to drop_at of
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

template <class Vec>
struct PlantOptionsT {
  FrictionParamsT<Vec> friction;
  DisturbanceParamsT<Vec> disturbance;
  SensorNoiseParamsT<Vec> sensor_noise;
  Vec torque_limit = infinite_joints(2);  // N·m, per joint
  PayloadSchedule payload_schedule;

  int joints() const { return static_cast<int>(torque_limit.size()); }
  bool saturates() const { return torque_limit.array().isFinite().any(); }
  bool any() const {
    return friction.enabled() || disturbance.enabled() || sensor_noise.enabled() || saturates() ||
           payload_schedule.enabled();
  }

  static Vec infinite_joints(int joints) {
    Vec v = zero_joints<Vec>(joints);
    v.setConstant(std::numeric_limits<double>::infinity());
    return v;
  }
  // The same options on `joints` joints (dynamic vector types; a fixed size keeps its own): every
  // per-joint value becomes `joints` entries of its default (zero; no torque limit), the rest is kept.
  PlantOptionsT resized_to(int joints) const {
    PlantOptionsT o = *this;
    if constexpr (Vec::SizeAtCompileTime == Eigen::Dynamic) {
      for (Vec* v : {&o.friction.viscous, &o.friction.coulomb, &o.disturbance.torque, &o.disturbance.amplitude,
                     &o.disturbance.phase, &o.disturbance.std_dev, &o.sensor_noise.q_std, &o.sensor_noise.dq_std}) {
        *v = zero_joints<Vec>(joints);
      }
      o.torque_limit = infinite_joints(joints);
    }
    return o;
  }
};

using FrictionParams = FrictionParamsT<Vec2>;
using DisturbanceParams = DisturbanceParamsT<Vec2>;
using SensorNoiseParams = SensorNoiseParamsT<Vec2>;
using PlantOptions = PlantOptionsT<Vec2>;

// The same options in another per-joint vector type (e.g. the config's VecX to the two-link
// arm's Vec2): the values copied entry by entry. The joint counts must agree.
template <class To, class From>
PlantOptionsT<To> plant_options_as(const PlantOptionsT<From>& o) {
  PlantOptionsT<To> out = PlantOptionsT<To>().resized_to(o.joints());
  if (out.joints() != o.joints()) {
    throw std::invalid_argument("plant options: options for " + std::to_string(o.joints()) + " joints on an arm of " +
                                std::to_string(out.joints()));
  }
  out.friction.viscous = o.friction.viscous;
  out.friction.coulomb = o.friction.coulomb;
  out.friction.smoothing = o.friction.smoothing;
  out.disturbance.type = o.disturbance.type;
  out.disturbance.torque = o.disturbance.torque;
  out.disturbance.amplitude = o.disturbance.amplitude;
  out.disturbance.frequency = o.disturbance.frequency;
  out.disturbance.phase = o.disturbance.phase;
  out.disturbance.std_dev = o.disturbance.std_dev;
  out.disturbance.bandwidth = o.disturbance.bandwidth;
  out.disturbance.components = o.disturbance.components;
  out.disturbance.seed = o.disturbance.seed;
  out.sensor_noise.q_std = o.sensor_noise.q_std;
  out.sensor_noise.dq_std = o.sensor_noise.dq_std;
  out.sensor_noise.seed = o.sensor_noise.seed;
  out.torque_limit = o.torque_limit;
  out.payload_schedule = o.payload_schedule;
  return out;
}

const char* to_string(DisturbanceType type);

}  // namespace fdcmac
