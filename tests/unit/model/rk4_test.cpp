// Tests for fdcmac::rk4_step (lib/fdcmac/model/rk4.hpp): the exact one-step map and fourth-order
// convergence on ẋ = λx, and energy conservation of the unforced arm.
#include "fdcmac/model/rk4.hpp"

#include <cmath>

#include <catch2/catch.hpp>

#include "fdcmac/model/arm.hpp"

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using fdcmac::Vec2;
using fdcmac::Vec4;

namespace {

// Integrates ẋ = λx from x(0) = 1 to t = 1 with n steps; returns |x_n − e^λ|.
double linear_error(double lambda, int n) {
  const double dt = 1.0 / n;
  double x = 1.0;
  for (int i = 0; i < n; ++i) {
    x = fdcmac::rk4_step(x, dt, [lambda](double s) { return lambda * s; });
  }
  return std::abs(x - std::exp(lambda));
}

}  // namespace

TEST_CASE("rk4_step on a linear system is the degree-4 Taylor polynomial of exp", "[rk4]") {
  // For ẋ = λx, classical RK4 gives exactly x (1 + z + z²/2 + z³/6 + z⁴/24), z = λ dt.
  for (double z : {-0.5, -0.1, 0.2, 1.0}) {
    const double x0 = 1.7;
    const double got = fdcmac::rk4_step(x0, z, [](double s) { return s; });
    CAPTURE(z);
    CHECK_THAT(got, WithinRel(x0 * (1.0 + z + z * z / 2.0 + z * z * z / 6.0 + z * z * z * z / 24.0),
                              1e-15));
  }
  // Vector state: ẋ = [x2, −x1] (rotation). One step of the same polynomial in the rotation
  // generator: x1 ← x1 (1 − dt²/2 + dt⁴/24) + x2 (dt − dt³/6).
  const double dt = 0.3;
  const Vec2 x(0.8, -0.4);
  const Vec2 got = fdcmac::rk4_step(x, dt, [](const Vec2& s) { return Vec2(s(1), -s(0)); });
  const double c = 1.0 - dt * dt / 2.0 + dt * dt * dt * dt / 24.0;
  const double s = dt - dt * dt * dt / 6.0;
  CHECK_THAT(got(0), WithinRel(c * x(0) + s * x(1), 1e-15));
  CHECK_THAT(got(1), WithinRel(-s * x(0) + c * x(1), 1e-15));
}

TEST_CASE("rk4_step converges at fourth order on x' = lambda x", "[rk4]") {
  // Halving dt divides the global error by 2⁴ = 16 asymptotically. Measured ratios for
  // n = 10 → 20, 20 → 40, 40 → 80 steps over t ∈ [0, 1]: λ = −1.3: 16.89, 16.44, 16.22;
  // λ = 0.9: 15.41, 15.70, 15.85. Accept [14.5, 17.5]: a third-order method gives ~8.
  for (double lambda : {-1.3, 0.9}) {
    for (int n : {10, 20, 40}) {
      const double ratio = linear_error(lambda, n) / linear_error(lambda, 2 * n);
      CAPTURE(lambda, n, ratio);
      CHECK(ratio > 14.5);
      CHECK(ratio < 17.5);
    }
  }
}

TEST_CASE("RK4 on the unforced arm conserves kinetic energy", "[rk4][arm]") {
  // No gravity, no friction, τ = 0: T = ½ q̇ᵀ M q̇ is a constant of motion. From
  // q = (1.0, −1.0), q̇ = (1.5, −2.0) at dt = 1 ms for 10 s, the measured maximum relative drift
  // |T(t) − T(0)| / T(0) is 1.44e-12; bound 1.5e-11 (~10×). Measured for comparison: explicit
  // midpoint (RK2) drifts 8.6e-7, and RK4 with the sign of V flipped 3.5.
  const fdcmac::Arm arm(fdcmac::ArmParams{});
  Vec4 x(1.0, -1.0, 1.5, -2.0);
  const double e0 = arm.kinetic_energy(x.head<2>(), x.tail<2>());
  const Vec2 tau = Vec2::Zero();
  auto f = [&](const Vec4& s) { return arm.state_derivative(s, tau); };
  double worst = 0.0;
  for (int i = 0; i < 10000; ++i) {
    x = fdcmac::rk4_step(x, 1e-3, f);
    const double e = arm.kinetic_energy(x.head<2>(), x.tail<2>());
    worst = std::max(worst, std::abs(e - e0) / e0);
  }
  CHECK(worst < 1.5e-11);
  // The arm really moved (not a trivially conserved rest state).
  CHECK(std::abs(x(0) - 1.0) > 0.1);
}
