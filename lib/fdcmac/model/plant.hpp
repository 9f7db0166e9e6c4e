// PlantT: the simulated arm as the controller meets it — the arm model's dynamics (gravity
// included) plus the plant options (model/plant_options.hpp): friction, disturbance, sensor
// noise, torque saturation and a payload picked up and dropped during the lap.
//
//   M(q) q̈ + V(q, q̇) + G(q) + τ_f(q̇) = sat(τ) + d(t)
//
// Written once for every arm model type (model/arm_model.hpp): Plant on the two-link closed form,
// PlantT<ArmDynamics> on any ArmDynamics (a chain from a robot description), each option per joint. With
// every option off, step() is the thesis's plant step (the very same arithmetic), so stored
// thesis results are reproduced bit for bit; a chain's step is RK4 on
// ẋ = [q̇; M⁻¹(τ − V − G)] through the arm's allocation-free ArmDynamics::forward_dynamics_into,
// its stages in workspaces (a PlantT<ArmDynamics> is not thread-safe: each run owns its own). Sensor noise is
// the only state beside the options: measure() draws from a seeded generator, so a run is
// deterministic. The definitions are in model/plant_impl.hpp, instantiated once per model
// (plant_two_link.cpp, outside unity batches: the hot RK4 step; plant_serial.cpp).
#pragma once

#include <cstdint>

#include "fdcmac/model/arm_model.hpp"
#include "fdcmac/model/disturbance.hpp"
#include "fdcmac/model/gaussian_noise.hpp"
#include "fdcmac/model/plant_model.hpp"
#include "fdcmac/model/plant_options.hpp"
#include "fdcmac/model/types.hpp"

namespace fdcmac {

// The RK4 stages of a dynamic-size state (and the torque a time-varying right-hand side adds up);
// fixed sizes keep theirs on the stack.
template <class State, bool Dynamic = State::SizeAtCompileTime == Eigen::Dynamic>
struct PlantWorkspace {};
template <class State>
struct PlantWorkspace<State, true> {
  State k1, k2, k3, k4, stage, tau;
};

template <class Model>
class PlantT {
 public:
  using Vec = ArmVec<Model>;
  using State = ArmState<Model>;
  using Point = ArmPoint<Model>;
  using Options = PlantOptionsT<Vec>;
  using Ops = PlantModel<Model>;

  // `arm`: the real arm, static payload included. Options left at their defaults fit any joint
  // count; set ones must have one entry per joint. Throws std::invalid_argument on bad options.
  explicit PlantT(typename Ops::Argument arm, const Options& options = Options());

  int joints() const { return joints_; }
  const Options& options() const { return options_; }

  // The arm's current dynamics (with the scheduled payload while it is carried).
  const Model& arm() const { return carrying_ ? Ops::get(carrying_arm_) : Ops::get(arm_); }
  bool carrying() const { return carrying_; }
  double carried_mass() const { return carrying_ ? options_.payload_schedule.mass : 0.0; }

  // Selects the arm for plant step `step_in_lap` of a lap of `lap_steps` steps.
  void set_lap_phase(int iteration, std::int64_t step_in_lap, std::int64_t lap_steps) {
    carrying_ = options_.payload_schedule.carried(iteration, step_in_lap, lap_steps);
  }

  // What the controller measures: the true q, q̇ plus the configured sensor noise. Inline: once
  // per control step; the noise, when on, out of line.
  void measure(const Vec& q, const Vec& dq, Vec& q_measured, Vec& dq_measured) {
    q_measured = q;
    dq_measured = dq;
    if (noisy_) add_sensor_noise(q_measured, dq_measured);
  }

  // The torque the actuators deliver: τ clipped to ±torque_limit per joint.
  Vec saturate(const Vec& tau) const {
    return tau.cwiseMax(-options_.torque_limit).cwiseMin(options_.torque_limit);
  }

  Vec disturbance(double t) const { return disturbance_(t); }

  // ẋ for x = [q; q̇] at time t under the applied (already saturated) torque.
  State state_derivative(double t, const State& x, const Vec& tau_applied) const;
  // One RK4 step of dt from (t, x) with tau_applied held (zero-order hold).
  State step(double t, const State& x, double dt, const Vec& tau_applied) const;
  // The same step on x itself (a chain's allocates nothing).
  void step_in_place(double t, State& x, double dt, const Vec& tau_applied) const;
  // The same at t = 0: for a plant whose right-hand side does not depend on time (no friction
  // or disturbance), any t.
  State state_derivative(const State& x, const Vec& tau) const { return state_derivative(0.0, x, tau); }
  State step(const State& x, double dt, const Vec& tau) const { return step(0.0, x, dt, tau); }
  void step_in_place(State& x, double dt, const Vec& tau) const { step_in_place(0.0, x, dt, tau); }

  // The tool position at q (the payload does not move it).
  Point tool_position(const Vec& q) const { return Ops::tool_position(arm_, q); }

  // T = ½ q̇ᵀ M q̇ of the current arm.
  double kinetic_energy(const State& x) const {
    return carrying_ ? Ops::kinetic_energy(carrying_arm_, x) : Ops::kinetic_energy(arm_, x);
  }
  // Kinetic plus potential energy of the current arm (the two-link closed form has U in closed form).
  template <class M = Model>
  double energy(const State& x) const {
    const M& a = arm();
    return a.kinetic_energy(x.template head<2>(), x.template tail<2>()) + a.potential_energy(x.template head<2>());
  }

 private:
  // measure()'s sensor noise, added to the measured q and q̇.
  void add_sensor_noise(Vec& q_measured, Vec& dq_measured);
  // ẋ into dx for a dynamic-size state, from the workspaces.
  void derivative_into(double t, const State& x, const Vec& tau_applied, State& dx) const;

  typename Ops::Holder arm_;
  int joints_;
  Options options_;
  typename Ops::Holder carrying_arm_;
  DisturbanceT<Vec> disturbance_;
  SharedNormals noise_;
  bool carrying_ = false;
  bool time_varying_ = false;  // friction or disturbance: the right-hand side depends on more than (x, τ)
  bool noisy_ = false;         // sensor noise on
  mutable PlantWorkspace<State> ws_;
};

using Plant = PlantT<Arm>;
extern template class PlantT<Arm>;
extern template class PlantT<ArmDynamics>;

}  // namespace fdcmac
