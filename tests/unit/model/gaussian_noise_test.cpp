// GaussianNoise: Box–Muller on the stream of 53-bit uniforms, against the same transform in long
// double (libm's logl, sqrtl, sinl, cosl) on the same uniforms.
#include "fdcmac/model/gaussian_noise.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

#include <catch2/catch.hpp>

#include "fdcmac/model/types.hpp"

using namespace fdcmac;

TEST_CASE("gaussian noise: each normal is Box–Muller of the stream's uniforms within 8 ε (long double reference)", "[plant]") {
  // The same engine and uniforms as GaussianNoise; the angle a = 2π u2 is the double the class
  // computes (its own rounding is shared, so the bound is relative to each normal's value): the
  // log (≤ 1 ulp), sqrt, sin and cos (fast_sincos: ≤ 2 ulp) and the product, at most
  // 8 ε |n| together. Pairs: the first normal is r cos a, the second r sin a.
  for (const std::uint64_t seed : {std::uint64_t{1}, std::uint64_t{20240611}, std::uint64_t{0xdeadbeef}}) {
    GaussianNoise noise(seed);
    std::mt19937_64 engine(seed);
    const auto uniform = [&engine] { return static_cast<double>(engine() >> 11) * 0x1.0p-53; };
    double worst = 0.0;  // in units of ε |n|
    for (int i = 0; i < 200000; ++i) {
      const double u1 = 1.0 - uniform();
      const double a = 2.0 * kPi * uniform();
      const long double r = std::sqrt(-2.0L * std::log(static_cast<long double>(u1)));
      const long double expected[2] = {r * std::cos(static_cast<long double>(a)), r * std::sin(static_cast<long double>(a))};
      for (const long double e : expected) {
        const double n = noise.normal();
        const long double err = std::abs(static_cast<long double>(n) - e);
        if (e != 0.0L) worst = std::max(worst, static_cast<double>(err / (std::numeric_limits<double>::epsilon() * std::abs(e))));
        if (!(err <= 8.0L * std::numeric_limits<double>::epsilon() * std::abs(e))) {
          CAPTURE(seed, i, n, static_cast<double>(e));
          FAIL("normal outside 8 eps of Box-Muller in long double");
        }
      }
    }
    CAPTURE(seed, worst);
    CHECK(worst <= 8.0);
  }
}
