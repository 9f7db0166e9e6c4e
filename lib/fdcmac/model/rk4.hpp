// rk4_step: one step of the classical fourth-order Runge–Kutta method (SPEC §3 [E12]: the
// plant is integrated with RK4 at step dt).
//
//   k1 = f(x),  k2 = f(x + dt/2 k1),  k3 = f(x + dt/2 k2),  k4 = f(x + dt k3)
//   x(t + dt) ≈ x + dt/6 (k1 + 2 k2 + 2 k3 + k4)
//
// f(x) returns dx/dt. The system is autonomous over the step: the caller holds the torque
// constant (zero-order hold) by capturing it in f. Local error O(dt⁵), global O(dt⁴).
// State may be a scalar or a fixed-size Eigen vector; f is always called with a State (never an
// expression template), so it may take `const State&` or `auto`.
#pragma once

namespace fdcmac {

template <class State, class Derivative>
State rk4_step(const State& x, double dt, Derivative&& f) {
  const double half = 0.5 * dt;
  const State k1 = f(x);
  const State k2 = f(State(x + half * k1));
  const State k3 = f(State(x + half * k2));
  const State k4 = f(State(x + dt * k3));
  return State(x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
}

// The same step for a non-autonomous f(t, x) (e.g. a time-varying disturbance torque):
//   k1 = f(t, x), k2 = f(t + dt/2, x + dt/2 k1), k3 = f(t + dt/2, x + dt/2 k2), k4 = f(t + dt, x + dt k3)
template <class State, class Derivative>
State rk4_step(double t, const State& x, double dt, Derivative&& f) {
  const double half = 0.5 * dt;
  const State k1 = f(t, x);
  const State k2 = f(t + half, State(x + half * k1));
  const State k3 = f(t + half, State(x + half * k2));
  const State k4 = f(t + dt, State(x + dt * k3));
  return State(x + (dt / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
}

}  // namespace fdcmac
