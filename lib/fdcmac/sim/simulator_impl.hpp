// simulate_laps (sim/simulator.hpp): the closed loop, written once for every arm model type and
// included only by simulator_two_link.cpp and simulator_serial.cpp. The body is the two-link
// loop: per plant step the lap phase (payload schedule), at control steps the measured state
// (sensor noise), the controller and sat(τ), then the sample (with d(t) when disturbed) and the
// RK4 step; fixed-size vectors stay on the stack, a chain's are sized once before the loop (no
// allocation per step from the loop itself).
#pragma once

#include <string>
#include <utility>

#include "fdcmac/sim/simulator.hpp"

namespace fdcmac {
namespace simulator_detail {

// x's first (q, Rates = false) or last (q̇, Rates = true) n entries: fixed-size blocks on a fixed-size state.
template <bool Rates, class State>
auto joint_half(State& x, Eigen::Index n) {
  constexpr int kHalf = State::SizeAtCompileTime == Eigen::Dynamic ? Eigen::Dynamic : State::SizeAtCompileTime / 2;
  if constexpr (kHalf == Eigen::Dynamic) {
    return Eigen::VectorBlock<State>(x, Rates ? n : 0, n);
  } else {
    return Eigen::VectorBlock<State, kHalf>(x, Rates ? kHalf : 0);
  }
}

}  // namespace simulator_detail

template <class Model>
SimulationResult simulate_laps(PlantT<Model>& plant, const std::vector<ScheduledLap<Model>>& laps, ControllerT<Model>& controller,
                               const SimulationOptions& options, std::int64_t lap_steps) {
  using Vec = ArmVec<Model>;
  using State = ArmState<Model>;
  auto positions = [](State& s, Eigen::Index n) { return simulator_detail::joint_half<false>(s, n); };
  auto rates = [](State& s, Eigen::Index n) { return simulator_detail::joint_half<true>(s, n); };
  const double dt = options.dt;
  const int n = plant.joints();
  std::size_t active = 0;
  LapReferenceT<Model>* current = laps[0].reference;

  RecorderT<Model> recorder(plant, controller, recorder_options(options, lap_steps));
  SimulationResult result;
  RunStatus& status = result.status;

  State x = zero_joints<State>(2 * n);
  positions(x, n) = current->joint(0).q;  // at rest at qd(0) (SPEC §2)
  Vec tau = zero_joints<Vec>(n);          // commanded, held over the control period
  Vec tau_applied = zero_joints<Vec>(n);  // what the actuators deliver: sat(τ)
  const bool disturbed = plant.options().disturbance.enabled();
  // Sized once (a chain's assignments below then allocate nothing).
  StepSampleT<Model> s;
  s.q = s.dq = s.tau = s.tau_applied = zero_joints<Vec>(n);
  if (disturbed) s.disturbance = zero_joints<Vec>(n);
  ControlInputT<Model> in;
  in.q = in.dq = zero_joints<Vec>(n);

  std::int64_t step = 0;
  int since_control = 0;  // step mod control_every, counted (a 64-bit division per step costs ~10 ns)
  for (int lap = 1; lap <= options.iterations && !status.diverged; ++lap) {
    while (active + 1 < laps.size() && laps[active + 1].from_iteration <= lap) current = laps[++active].reference;
    recorder.begin_lap(lap);
    for (std::int64_t k = 0; k < lap_steps; ++k, ++step) {
      const double t = static_cast<double>(step) * dt;
      const JointReferenceT<Vec>& r = current->joint(k);
      s.q = positions(x, n);
      s.dq = rates(x, n);
      const bool control_step = since_control == 0;
      if (++since_control == options.control_every) since_control = 0;
      plant.set_lap_phase(lap, k, lap_steps);
      if (control_step) {
        in.t = t;
        in.ref = r;
        plant.measure(s.q, s.dq, in.q, in.dq);
        tau = controller.compute(in);
        tau_applied = plant.saturate(tau);
        ++result.control_steps;
        if (control_diverges(tau, controller, options)) {
          status.stop(lap, t, control_divergence(tau, controller, options).value_or("controller fault"));
          break;
        }
      }
      s.t = t;
      s.ref = &r;
      s.p_des = &current->tool(k);
      s.tau = tau;
      s.tau_applied = tau_applied;
      if (disturbed) s.disturbance = plant.disturbance(t);
      s.p = plant.tool_position(s.q);
      recorder.sample(s, k, control_step);

      plant.step_in_place(t, x, dt, tau_applied);
      ++result.plant_steps;
      if (state_diverges(x, rates(x, n), options)) {
        status.stop(lap, t + dt, std::move(*state_divergence(x, rates(x, n), options)));
        break;
      }
    }
    recorder.end_lap();  // a diverged lap keeps its partial row; `samples` says how much it holds
  }
  result.iterations = std::move(recorder.iterations());
  result.trace = std::move(recorder.trace());
  return result;
}

}  // namespace fdcmac
