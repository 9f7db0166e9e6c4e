// GaussianNoise: Box–Muller on the stream of 53-bit uniforms, against the same transform in long
// double (libm's logl, sqrtl, sinl, cosl) on the same uniforms; SharedNormals: the same normals,
// replayed or drawn.
#include "fdcmac/model/gaussian_noise.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <vector>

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

TEST_CASE("shared normals: a replay is the recording, and past the tape the normals of GaussianNoise(seed) go on, bit for bit", "[plant]") {
  constexpr std::uint64_t seed = 0x5e45e001;  // a seed no other test shares: its first source records
  const auto fresh = [](int count) {  // seed: a constant, not captured
    GaussianNoise noise(seed);
    std::vector<double> out;
    for (int i = 0; i < count; ++i) out.push_back(noise.normal());
    return out;
  };
  const std::vector<double> expected = fresh(5001);
  {
    SharedNormals recording(seed, true);
    SharedNormals alone(seed, true);  // the recording is not published yet: draws by itself
    SharedNormals plain(seed, false);
    for (int i = 0; i < 3001; ++i) {  // odd: the tape ends inside a Box–Muller pair
      const double r = recording.normal(), a = alone.normal(), p = plain.normal();
      if (!(r == expected[i] && a == expected[i] && p == expected[i])) FAIL("a drawing source differs at " << i);
    }
  }  // published: 3 001 normals
  SharedNormals replaying(seed, true), copy_later(seed, true);
  for (int i = 0; i < 5001; ++i) {
    if (!(replaying.normal() == expected[i])) FAIL("a replaying source differs at " << i << " (tape: 3001)");
  }
  for (int i = 0; i < 10; ++i) CHECK(copy_later.normal() == expected[i]);
  SharedNormals copy(copy_later);  // a copy goes on from where the original is, recording nothing
  for (int i = 10; i < 3500; ++i) {
    if (!(copy.normal() == expected[i])) FAIL("a copied source differs at " << i);
  }
}
