// Plant: the simulated arm as the controller meets it — the Arm's dynamics (gravity included when
// ArmParams::gravity > 0) plus the PlantOptions: friction, disturbance, sensor noise, torque
// saturation and a payload picked up and dropped during the lap.
//
//   M(q) q̈ + V(q, q̇) + G(q) + τ_f(q̇) = sat(τ) + d(t)
//
// With every option off, step() is the thesis's plant step (the very same arithmetic), so stored
// thesis results are reproduced bit for bit. Sensor noise is the only state beside the options:
// measure() draws from a seeded generator, so a run is deterministic.
#pragma once

#include <cstdint>

#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/disturbance.hpp"
#include "fdcmac/model/gaussian_noise.hpp"
#include "fdcmac/model/plant_options.hpp"
#include "fdcmac/model/types.hpp"

namespace fdcmac {

class Plant {
 public:
  // `arm`: the real arm, static payload included. Throws std::invalid_argument on bad options.
  explicit Plant(const ArmParams& arm, const PlantOptions& options = {});

  const PlantOptions& options() const { return options_; }

  // The arm's current dynamics (with the scheduled payload while it is carried).
  const Arm& arm() const { return carrying_ ? carrying_arm_ : arm_; }
  bool carrying() const { return carrying_; }
  double carried_mass() const { return carrying_ ? options_.payload_schedule.mass : 0.0; }

  // Selects the arm for plant step `step_in_lap` of a lap of `lap_steps` steps.
  void set_lap_phase(int iteration, std::int64_t step_in_lap, std::int64_t lap_steps) {
    carrying_ = options_.payload_schedule.carried(iteration, step_in_lap, lap_steps);
  }

  // What the controller measures: the true q, q̇ plus the configured sensor noise.
  void measure(const Vec2& q, const Vec2& dq, Vec2& q_measured, Vec2& dq_measured);

  // The torque the actuators deliver: τ clipped to ±torque_limit per joint.
  Vec2 saturate(const Vec2& tau) const {
    return tau.cwiseMax(-options_.torque_limit).cwiseMin(options_.torque_limit);
  }

  Vec2 disturbance(double t) const { return disturbance_(t); }

  // ẋ for x = [q; q̇] at time t under the applied (already saturated) torque.
  Vec4 state_derivative(double t, const Vec4& x, const Vec2& tau_applied) const;

  // One RK4 step of dt from (t, x) with tau_applied held (zero-order hold).
  Vec4 step(double t, const Vec4& x, double dt, const Vec2& tau_applied) const;

  // Kinetic plus potential energy of the current arm.
  double energy(const Vec4& x) const;

 private:
  PlantOptions options_;
  Arm arm_;
  Arm carrying_arm_;
  Disturbance disturbance_;
  GaussianNoise noise_;
  bool carrying_ = false;
  bool time_varying_ = false;  // friction or disturbance: the right-hand side depends on more than (x, τ)
};

}  // namespace fdcmac
