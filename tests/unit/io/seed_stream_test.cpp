#include "fdcmac/io/seed_stream.hpp"

#include <cmath>
#include <set>
#include <vector>

#include <catch2/catch.hpp>

#include "fdcmac/model/gaussian_noise.hpp"

using namespace fdcmac;

namespace {

// Pearson correlation of n standard normals from two seeds.
double correlation(std::uint64_t a, std::uint64_t b, int n) {
  GaussianNoise x(a), y(b);
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (int i = 0; i < n; ++i) {
    const double u = x.normal(), v = y.normal();
    sx += u; sy += v; sxx += u * u; syy += v * v; sxy += u * v;
  }
  const double cov = sxy - sx * sy / n, vx = sxx - sx * sx / n, vy = syy - sy * sy / n;
  return cov / std::sqrt(vx * vy);
}

}  // namespace

TEST_CASE("seed stream: splitmix64 gives the reference generator's outputs", "[seeds]") {
  // Vigna's splitmix64.c: state 0 → 0xe220a8397b1dcdaf; state 1234567 → 6457827717110365317,
  // 3203168211198807973, 9817491932198370423 (the state advancing by 0x9e3779b97f4a7c15).
  CHECK(splitmix64(0) == 0xe220a8397b1dcdafULL);
  std::uint64_t state = 1234567;
  CHECK(splitmix64(state) == 6457827717110365317ULL);
  state += 0x9e3779b97f4a7c15ULL;
  CHECK(splitmix64(state) == 3203168211198807973ULL);
  state += 0x9e3779b97f4a7c15ULL;
  CHECK(splitmix64(state) == 9817491932198370423ULL);
}

TEST_CASE("seed stream: the documented mixing of seed, replicate and name, within the seed keys' range", "[seeds]") {
  // h = mix(mix(seed) ^ replicate), then mix(h ^ byte) per byte of the name, >> 2.
  std::uint64_t h = splitmix64(splitmix64(7) ^ 3);
  for (unsigned char ch : std::string("ab")) h = splitmix64(h ^ ch);
  CHECK(seed_stream(7, 3, "ab") == (h >> 2));
  for (std::uint64_t seed : {0ULL, 1ULL, ~0ULL}) {
    for (std::uint64_t r = 0; r < 50; ++r) CHECK(seed_stream(seed, r, "plant.disturbance") < (1ULL << 62));
  }
}

TEST_CASE("seed stream: seeds, replicates and sources give distinct streams", "[seeds]") {
  std::set<std::uint64_t> seen;
  const char* sources[] = {"plant.disturbance", "plant.sensor_noise", "perturbation", "task.path"};
  for (std::uint64_t seed = 0; seed < 10; ++seed) {
    for (std::uint64_t r = 0; r < 100; ++r) {
      for (const char* s : sources) seen.insert(seed_stream(seed, r, s));
    }
  }
  CHECK(seen.size() == 10u * 100u * 4u);
}

TEST_CASE("seed stream: two streams are uncorrelated within what N samples allow", "[seeds]") {
  // For independent normals the sample correlation is ≈ N(0, 1/N): |r| < 4/√N fails with
  // probability 6e-5 per pair.
  const int n = 20000;
  const double bound = 4.0 / std::sqrt(static_cast<double>(n));
  CHECK(std::abs(correlation(seed_stream(1, 0, "plant.disturbance"), seed_stream(1, 0, "plant.sensor_noise"), n)) < bound);
  CHECK(std::abs(correlation(seed_stream(1, 0, "plant.sensor_noise"), seed_stream(1, 1, "plant.sensor_noise"), n)) < bound);
  CHECK(std::abs(correlation(seed_stream(1, 0, "perturbation"), seed_stream(2, 0, "perturbation"), n)) < bound);
  // The check can fail: the same stream against itself is correlated 1.
  CHECK(correlation(seed_stream(1, 0, "x"), seed_stream(1, 0, "x"), n) == Approx(1.0));
}
