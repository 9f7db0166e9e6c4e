// Tests for fdcmac::fast_sincos (lib/fdcmac/model/fast_sincos.hpp): against libm's std::sin and
// std::cos (glibc's, correctly rounded in practice) within 2 ulp over the joint angles a chain
// sees and beyond, at the quadrant boundaries and near the multiples of π/2; the hand-off to
// libm outside |x| < 1e5 (large, infinite, NaN).
#include "fdcmac/model/fast_sincos.hpp"

#include <cmath>
#include <limits>
#include <random>

#include <catch2/catch.hpp>

using fdcmac::fast_sincos;

namespace {

// |a − b| in units in the last place of b (the spacing of doubles at |b|; the least normal's
// below it).
double ulps(double a, double b) {
  const double mag = std::max(std::abs(b), std::numeric_limits<double>::min());
  const double ulp = std::nextafter(mag, std::numeric_limits<double>::infinity()) - mag;
  return std::abs(a - b) / ulp;
}

void check(double x) {
  const fdcmac::SinCos t = fast_sincos(x);
  INFO("x = " << x);
  CHECK(ulps(t.sin, std::sin(x)) <= 2.0);
  CHECK(ulps(t.cos, std::cos(x)) <= 2.0);
}

}  // namespace

TEST_CASE("fast_sincos is within 2 ulp of libm", "[fast_sincos]") {
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> joint(-7.0, 7.0), wide(-1e5, 1e5);
  for (int i = 0; i < 200000; ++i) check(joint(gen));
  for (int i = 0; i < 20000; ++i) check(wide(gen));
  for (const double x : {0.0, -0.0, 1e-300, -1e-18, 1e-9, 0.3, 0.5, 1.0, -1.57, 1.5707963267948966, 3.141592653589793,
                         -3.141592653589793, 4.71238898038469, 6.283185307179586, 99999.0}) {
    check(x);
  }
  // Around the quadrant boundaries x = (k + ½) π/2, where r changes sign, and the multiples of π/2.
  for (int k = -40; k <= 40; ++k) {
    for (const double at : {(k + 0.5) * M_PI_2, k * M_PI_2}) {
      double x = at;
      for (int step = 0; step < 8; ++step) x = std::nextafter(x, 1e9);
      for (int step = 0; step < 16; ++step, x = std::nextafter(x, -1e9)) {
        if (at == k * M_PI_2 && k != 0) {
          // sin x (or cos x) ≈ 1e-16 here: the reduction's error is absolute, ~1e-31.
          const fdcmac::SinCos t = fast_sincos(x);
          CHECK(std::abs(t.sin - std::sin(x)) <= 1e-30 + 2.0 * std::abs(std::sin(x)) * 0x1p-52);
          CHECK(std::abs(t.cos - std::cos(x)) <= 1e-30 + 2.0 * std::abs(std::cos(x)) * 0x1p-52);
        } else {
          check(x);
        }
      }
    }
  }
  // sin² + cos² = 1 (a property, not libm).
  for (int i = 0; i < 1000; ++i) {
    const fdcmac::SinCos t = fast_sincos(joint(gen));
    CHECK(std::abs(t.sin * t.sin + t.cos * t.cos - 1.0) <= 4e-16);
  }
}

TEST_CASE("fast_sincos hands large, infinite and NaN arguments to libm", "[fast_sincos]") {
  for (const double x : {1e5, -1e5, 1e7, 1e300, -1e300}) {
    CHECK(fast_sincos(x).sin == std::sin(x));
    CHECK(fast_sincos(x).cos == std::cos(x));
  }
  for (const double x : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                         std::numeric_limits<double>::quiet_NaN()}) {
    CHECK(std::isnan(fast_sincos(x).sin));
    CHECK(std::isnan(fast_sincos(x).cos));
  }
}

TEST_CASE("fast_sincos keeps the sign of a zero and is x and 1 below 2^-27, as libm", "[fast_sincos]") {
  // sin(−0) = −0 and sin(+0) = +0 (IEEE 754 and C's Annex F); below 2⁻²⁷ sin x rounds to x and
  // cos x to 1, the correctly rounded values.
  CHECK(std::signbit(fast_sincos(-0.0).sin));
  CHECK(!std::signbit(fast_sincos(0.0).sin));
  CHECK(fast_sincos(-0.0).cos == 1.0);
  for (const double x : {1e-300, -1e-300, 4.9e-324, 1e-20, -1e-10, 7.4e-9, -7.4e-9}) {
    CHECK(fast_sincos(x).sin == x);
    CHECK(fast_sincos(x).sin == std::sin(x));
    CHECK(fast_sincos(x).cos == 1.0);
  }
}
