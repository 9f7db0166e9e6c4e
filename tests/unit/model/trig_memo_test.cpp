#include "fdcmac/model/trig_memo.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

#include "fdcmac/model/fast_sincos.hpp"

using namespace fdcmac;

namespace {
// |a − b| in units in the last place of b (the spacing of doubles at |b|; the least normal's below it).
double ulps_of(double a, double b) {
  const double mag = std::max(std::abs(b), std::numeric_limits<double>::min());
  return std::abs(a - b) / (std::nextafter(mag, std::numeric_limits<double>::infinity()) - mag);
}
}  // namespace

TEST_CASE("trig memo: fast_sincos's bits, within 2 ulp of std::sin and std::cos, repeated or not", "[arm][trig]") {
  for (double x : {0.3, 0.3, -1.25, 2.0, 2.0, 1e-300, -3.14159, 1e6}) {
    const SinCos t = sincos_memo(x);
    INFO("x = " << x);
    CHECK(t.sin == fast_sincos(x).sin);
    CHECK(t.cos == fast_sincos(x).cos);
    CHECK(ulps_of(t.sin, std::sin(x)) <= 2.0);
    CHECK(ulps_of(t.cos, std::cos(x)) <= 2.0);
  }
}

TEST_CASE("trig memo: arguments equal as numbers but not as bits are told apart", "[arm][trig]") {
  sincos_memo(0.0);
  const SinCos neg = sincos_memo(-0.0);  // sin(−0) = −0
  CHECK(neg.sin == 0.0);
  CHECK(std::signbit(neg.sin));
  const SinCos nan = sincos_memo(std::numeric_limits<double>::quiet_NaN());
  CHECK(std::isnan(nan.sin));
  CHECK(std::isnan(nan.cos));
  CHECK(sincos_memo(0.5).cos == fast_sincos(0.5).cos);  // a NaN before does not stick
}

TEST_CASE("trig near: sin and cos from a nearby angle within 2 ulp of std::sin and std::cos", "[arm][trig]") {
  // The angle-sum step over |x − x0| ≤ 1/64 against libm's own values at x, over a grid of bases
  // around the circle and offsets from 1e-12 to the limit, both signs.
  const double ulp1 = std::numeric_limits<double>::epsilon();  // one ulp of values in [1, 2)
  double worst = 0.0;
  for (int i = -400; i <= 400; ++i) {
    const double x0 = 0.0101 * i;
    const SinCos base{std::sin(x0), std::cos(x0)};
    for (double d : {1e-12, 3.3e-9, 1e-6, 2.5e-4, 1e-3, 7.7e-3, 0.0156, 0.015625}) {
      for (double sign : {1.0, -1.0}) {
        const double x = x0 + sign * d;
        const SinCos t = sincos_near(x, x0, base);
        worst = std::max({worst, std::abs(t.sin - std::sin(x)), std::abs(t.cos - std::cos(x))});
      }
    }
  }
  CHECK(worst <= 2.0 * ulp1);
}

TEST_CASE("trig near: the base itself at d = 0, the memo's values beyond 1/64 or for a non-finite angle", "[arm][trig]") {
  const double x0 = -1.1;
  const SinCos base{std::sin(x0), std::cos(x0)};
  const SinCos same = sincos_near(x0, x0, base);
  CHECK(same.sin == base.sin);
  CHECK(same.cos == base.cos);
  for (double x : {x0 + 0.0157, x0 - 0.02, x0 + 3.0}) {
    const SinCos far = sincos_near(x, x0, base);
    CHECK(far.sin == fast_sincos(x).sin);
    CHECK(far.cos == fast_sincos(x).cos);
  }
  const SinCos nan = sincos_near(std::numeric_limits<double>::quiet_NaN(), x0, base);
  CHECK(std::isnan(nan.sin));
  CHECK(std::isnan(nan.cos));
}
