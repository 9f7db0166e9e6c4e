// Tests for WaypointsPath's `spline` profile (lib/fdcmac/task/waypoints_path.hpp), the periodic
// minimum-jerk interpolant, against independent values: it passes through each point at its
// time; both sides of every knot (the lap's end included) agree in p … p⁽⁴⁾; ṗ and p̈ match
// central differences, across the knots too; points on a circle at equal times give nearly the
// circle (the cardinal-spline error bound); its jerk integral is below the `stop` profile's
// closed form and stationary: a C⁴ periodic perturbation through zero at the knots raises it.
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>

#include "fdcmac/task/waypoints_path.hpp"
#include "path_properties.hpp"

using Catch::Matchers::Contains;
using namespace fdcmac;

namespace {

WaypointsParams uneven_quad() {
  WaypointsParams p;
  p.points = {Vec2(-0.1, 1.1), Vec2(0.1, 1.15), Vec2(0.05, 1.3), Vec2(-0.12, 1.25)};
  p.times = {0.0, 2.0, 5.0, 7.5};
  p.period = 10.0;
  return p;
}

double duration(const WaypointsParams& p, std::size_t i) {
  return (i + 1 < p.times.size() ? p.times[i + 1] : p.period) - p.times[i];
}

// ∫ f over each segment by composite 5-point Gauss–Legendre (exact for polynomials of degree
// ≤ 9 per piece, so exact for a quintic's squared jerk): f(i, τ) on segment i, τ ∈ [0, Δ_i].
template <class F>
double integrate_segments(const WaypointsParams& p, F&& f, int pieces = 1) {
  const double x[5] = {0.0, -0.5384693101056831, 0.5384693101056831, -0.9061798459386640, 0.9061798459386640};
  const double w[5] = {0.5688888888888889, 0.4786286704993665, 0.4786286704993665, 0.2369268850561891, 0.2369268850561891};
  double sum = 0.0;
  for (std::size_t i = 0; i < p.points.size(); ++i) {
    const double h = duration(p, i) / pieces;
    for (int k = 0; k < pieces; ++k) {
      for (int g = 0; g < 5; ++g) sum += 0.5 * h * w[g] * f(i, h * (k + 0.5 + 0.5 * x[g]));
    }
  }
  return sum;
}

WaypointsParams circle_points(std::size_t n, double radius, double period) {
  WaypointsParams p;
  for (std::size_t i = 0; i < n; ++i) {
    const double th = 2.0 * kPi * static_cast<double>(i) / static_cast<double>(n);
    p.points.push_back(Vec2(0.0, 1.2) + radius * Vec2(std::cos(th), std::sin(th)));
  }
  p.period = period;
  p.times = equal_times(n, period);
  return p;
}

}  // namespace

TEST_CASE("WaypointsPath spline is the default and passes through each point at its time without stopping",
          "[task][paths][spline]") {
  const WaypointsParams p = uneven_quad();
  CHECK(p.profile == WaypointsProfile::spline);
  const WaypointsPath path(p);
  for (std::size_t i = 0; i < 4; ++i) {
    CAPTURE(i);
    CHECK((path.cartesian(p.times[i]).p - p.points[i]).norm() < 1e-15);
    // The segment's quintic ends at the next point (the end conditions, evaluated at τ = Δ_i).
    CHECK((path.segment_derivative(i, duration(p, i), 0) - p.points[(i + 1) % 4]).norm() < 1e-14);
    CHECK(path.cartesian(p.times[i]).dp.norm() > 1e-3);  // the stop profile's is 0 here
  }
  CHECK((path.cartesian(p.period).p - p.points[0]).norm() < 1e-15);
}

TEST_CASE("WaypointsPath spline is C4 at every knot and across the lap, its derivatives match differences",
          "[task][paths][spline]") {
  const WaypointsParams p = uneven_quad();
  const WaypointsPath path(p);
  const std::size_t n = p.points.size();
  double largest_fifth_jump = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t before = (i + n - 1) % n;  // the segment ending at knot i (i = 0: the lap's last)
    for (int k = 0; k <= 5; ++k) {
      CAPTURE(i, k);
      const Vec2 left = path.segment_derivative(before, duration(p, before), k);
      const Vec2 right = path.segment_derivative(i, 0.0, k);
      // Rounding of a quintic's k-th derivative: ~1e-15 · (its size); the bound leaves 100×.
      const double scale = std::max(left.norm(), right.norm());
      if (k <= 4) CHECK((left - right).norm() < 1e-13 * (1.0 + scale));
      if (k == 5) largest_fifth_jump = std::max(largest_fifth_jump, (left - right).norm() / scale);
    }
  }
  CHECK(largest_fifth_jump > 0.1);  // p⁽⁵⁾ jumps: a spline, not one quintic
  // Central differences across the knots themselves too (a C² jump there would show as O(1/h)).
  std::vector<double> times = fdcmac::test::spread_times(p.period, 30);
  times.insert(times.end(), p.times.begin() + 1, p.times.end());
  times.push_back(p.period);  // knot 0, where laps join (t − h must stay ≥ 0)
  fdcmac::test::check_path_properties(path, ArmParams{}, times);
  fdcmac::test::check_c2_across_lap(path);
}

// The error of quintic spline interpolation at uniform knots (spacing h, periodic: the
// cardinal case) is at most K_6 (h/π)⁶ ‖f⁽⁶⁾‖∞ with the Favard constant K_6 = 61π⁶/46080, the
// known sharp constant for odd-degree cardinal interpolation (quoted from the literature, not
// re-derived here: the measured errors below sit 20× under it and fall at the h⁶ rate). Each coordinate of the circle c + R(cos ωt, sin ωt) has ‖f⁽⁶⁾‖ = Rω⁶, ωh = 2π/n:
// per coordinate |e| ≤ (61/46080) R (2π/n)⁶, ×√2 for the distance. Measured (R = 0.1 m):
// n = 8: 2.1e-6 m (bound 4.4e-5 m); n = 16: 2.6e-8 m (bound 6.9e-7 m): the h⁶ rate (÷ 80 ≈ 2⁶).
TEST_CASE("WaypointsPath spline through points on a circle at equal times stays within the cardinal-spline bound",
          "[task][paths][spline]") {
  const double radius = 0.1, period = 12.0, omega = 2.0 * kPi / period;
  for (std::size_t n : {8u, 16u}) {
    CAPTURE(n);
    const WaypointsPath path(circle_points(n, radius, period));
    double worst = 0.0, worst_speed = 0.0;
    for (int k = 0; k < 2000; ++k) {
      const double t = period * (k + 0.5) / 2000.0;
      const Vec2 circle = Vec2(0.0, 1.2) + radius * Vec2(std::cos(omega * t), std::sin(omega * t));
      const CartesianReference c = path.cartesian(t);
      worst = std::max(worst, (c.p - circle).norm());
      worst_speed = std::max(worst_speed, std::abs(c.dp.norm() - radius * omega));
    }
    const double bound = std::sqrt(2.0) * 61.0 / 46080.0 * radius * std::pow(2.0 * kPi / static_cast<double>(n), 6);
    CAPTURE(worst, bound, worst_speed);
    CHECK(worst < bound);
    CHECK(worst_speed < radius * omega * 1e-3);  // measured 5.4e-5 Rω at n = 8, 7.6e-7 Rω at n = 16
  }
}

TEST_CASE("WaypointsPath spline has less jerk than the stop profile and is stationary under C4 perturbations",
          "[task][paths][spline]") {
  WaypointsParams p = uneven_quad();
  const WaypointsPath spline(p);
  auto jerk = [&](std::size_t i, double tau) { return spline.segment_derivative(i, tau, 3); };
  const double j_spline = integrate_segments(p, [&](std::size_t i, double tau) { return jerk(i, tau).squaredNorm(); });
  // The stop profile: p⃛ = D m‴(τ/Δ)/Δ³ with ∫₀¹ m‴² = ∫(60 − 360s + 360s²)² ds = 720, so Σ 720‖D_i‖²/Δ_i⁵.
  double j_stop = 0.0;
  for (std::size_t i = 0; i < 4; ++i) j_stop += 720.0 * (p.points[(i + 1) % 4] - p.points[i]).squaredNorm() / std::pow(duration(p, i), 5);
  CAPTURE(j_spline, j_stop);
  CHECK(j_spline < j_stop);  // measured: 0.0157 vs 1.43 m²/s⁵, 91× less
  // φ = sin⁵(π τ/Δ_i) on each segment: zero at the knots with its first four derivatives, so
  // spline + ε φ u is again a C⁴ periodic interpolant. sin⁵x = (10 sin x − 5 sin 3x + sin 5x)/16,
  // φ‴ = (π/Δ)³ (−10 cos x + 135 cos 3x − 125 cos 5x)/16.
  auto phi3 = [&](std::size_t i, double tau) {
    const double w = kPi / duration(p, i), x = w * tau;
    return w * w * w * (-10.0 * std::cos(x) + 135.0 * std::cos(3 * x) - 125.0 * std::cos(5 * x)) / 16.0;
  };
  for (const Vec2& u : {Vec2(1.0, 0.0), Vec2(0.6, -0.8)}) {
    CAPTURE(u.transpose());
    const double cross = integrate_segments(p, [&](std::size_t i, double tau) { return phi3(i, tau) * u.dot(jerk(i, tau)); }, 40);
    const double j_phi = integrate_segments(p, [&](std::size_t i, double tau) { return phi3(i, tau) * phi3(i, tau); }, 40);
    // Stationary: the first variation ∫ p⃛·φ‴u vanishes (to quadrature rounding, ≪ √(J J_φ)).
    CHECK(std::abs(cross) < 1e-9 * std::sqrt(j_spline * j_phi));
    for (double eps : {1e-3, -1e-3, 1e-2}) {
      CAPTURE(eps);
      const double j_perturbed = integrate_segments(
          p, [&](std::size_t i, double tau) { return (jerk(i, tau) + eps * phi3(i, tau) * u).squaredNorm(); }, 40);
      CHECK(j_perturbed > j_spline);
    }
  }
}

TEST_CASE("WaypointsPath spline refuses more than 1000 points", "[task][paths][spline]") {
  const WaypointsParams p = circle_points(1001, 0.1, 12.0);
  CHECK_THROWS_WITH(WaypointsPath(p), Contains("the spline profile takes at most 1000 points, got 1001"));
  WaypointsParams stop = p;
  stop.profile = WaypointsProfile::stop;
  CHECK_NOTHROW(WaypointsPath(stop));
}
