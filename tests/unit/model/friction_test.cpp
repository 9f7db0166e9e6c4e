// The friction's smoothed sign (model/friction.hpp) against an independent tanh: long double's
// tanhl (64-bit significand, 11 bits beyond double), over the whole range of doubles.
#include "fdcmac/model/friction.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include <catch2/catch.hpp>

using namespace fdcmac;

namespace {

// |y − exact| in units of the last place of the exact value rounded to double.
double ulps_from(double y, long double exact) {
  const double rounded = static_cast<double>(exact);
  const double ulp = std::nextafter(std::abs(rounded), std::numeric_limits<double>::infinity()) - std::abs(rounded);
  return static_cast<double>(std::abs(static_cast<long double>(y) - exact) / ulp);
}

}  // namespace

TEST_CASE("friction: the smoothed sign is tanh within 1.5 ulp from 0.55, libm's tanh below, odd, and exactly ±1 from 20", "[plant]") {
  double worst = 0.0, worst_x = 0.0, libm = 0.0;
  auto check = [&](double x) {
    const double y = smooth_sign(x);
    const long double exact = std::tanh(static_cast<long double>(x));
    if (std::abs(x) < 0.55) {
      if (!(y == std::tanh(x))) FAIL("not libm's tanh at " << x);
      libm = std::max(libm, ulps_from(y, exact));
      return;
    }
    const double e = ulps_from(y, exact);
    if (e > worst) worst = e, worst_x = x;
    if (!(smooth_sign(-x) == -y)) FAIL("not odd at " << x);
  };
  // Dense where the branches meet (0.55 and 20) and where the friction runs (|q̇|/smoothing ≲ 50).
  for (int k = 0; k <= 2000000; ++k) check(k * 2.5e-5);
  // Every binade, from subnormals to the largest double.
  std::mt19937_64 random(5);
  std::uniform_real_distribution<double> mantissa(1.0, 2.0);
  for (int e = -1074; e <= 1023; ++e) {
    for (int k = 0; k < 200; ++k) check(std::ldexp(mantissa(random), e));
  }
  CAPTURE(worst, worst_x, libm);
  CHECK(worst <= 1.5);  // (1 − t)/(1 + t), |x| ≥ 0.55; below, libm's own (libm: ≈ 2 ulp there)
  CHECK(smooth_sign(20.0) == 1.0);
  CHECK(smooth_sign(-1e300) == -1.0);
  CHECK(smooth_sign(std::numeric_limits<double>::infinity()) == 1.0);
  CHECK(std::isnan(smooth_sign(std::numeric_limits<double>::quiet_NaN())));
  CHECK(std::signbit(smooth_sign(-0.0)));
  // The friction torque it serves: F_c sgn(q̇) with the smoothed sign, the exact sign without.
  CHECK(friction_sign(0.1, 0.01) == smooth_sign(10.0));
  CHECK(friction_sign(-0.3, 0.0) == -1.0);
  CHECK(friction_sign(0.0, 0.0) == 0.0);
}
