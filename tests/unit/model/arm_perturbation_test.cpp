#include "fdcmac/model/arm_perturbation.hpp"

#include <cmath>

#include <catch2/catch.hpp>

#include "fdcmac/model/gaussian_noise.hpp"

using namespace fdcmac;
using D = ArmPerturbation::Distribution;

TEST_CASE("perturbation: p = 0 leaves the arm exactly as it is", "[perturbation]") {
  ArmPerturbation p;
  p.fraction = 0.0;
  p.seed = 12345;
  const ArmParams arm{0.7, 0.3, 1.1, 0.9, 9.81};
  const ArmParams out = perturbed(arm, p);
  CHECK(out.m1 == arm.m1);
  CHECK(out.m2 == arm.m2);
  CHECK(out.l1 == arm.l1);
  CHECK(out.l2 == arm.l2);
  for (double f : perturbation_factors(p)) CHECK(f == 1.0);
}

TEST_CASE("perturbation: uniform factors are 1 + p(2u - 1) of the seed's uniforms, m1 m2 l1 l2 in order", "[perturbation]") {
  ArmPerturbation p;
  p.fraction = 0.2;
  p.seed = 99;
  GaussianNoise draw(99);
  const auto f = perturbation_factors(p);
  for (double factor : f) CHECK(factor == 1.0 + 0.2 * (2.0 * draw.uniform() - 1.0));
  const ArmParams arm;
  const ArmParams out = perturbed(arm, p);
  CHECK(out.m1 == arm.m1 * f[0]);
  CHECK(out.m2 == arm.m2 * f[1]);
  CHECK(out.l1 == arm.l1 * f[2]);
  CHECK(out.l2 == arm.l2 * f[3]);
  CHECK(out.gravity == arm.gravity);
}

TEST_CASE("perturbation: factors stay within 1 ± p and have the distribution's moments", "[perturbation]") {
  // Over many seeds: uniform on [1 − p, 1 + p) has mean 1, variance p²/3; the normal of
  // standard deviation p/2 truncated to ±p (±2σ) has variance (p/2)²·(1 − 2·2φ(2)/(2Φ(2) − 1)) = 0.7737·(p/2)².
  const double p = 0.3;
  for (D d : {D::uniform, D::normal}) {
    double sum = 0, sum2 = 0;
    int n = 0;
    for (std::uint64_t seed = 0; seed < 5000; ++seed) {
      ArmPerturbation a;
      a.fraction = p;
      a.distribution = d;
      a.seed = seed;
      for (double f : perturbation_factors(a)) {
        CHECK(std::abs(f - 1.0) <= p);
        sum += f - 1.0;
        sum2 += (f - 1.0) * (f - 1.0);
        ++n;
      }
    }
    const double mean = sum / n, var = sum2 / n - mean * mean;
    const double expected = d == D::uniform ? p * p / 3.0 : 0.7737 * p * p / 4.0;
    CAPTURE(static_cast<int>(d), mean, var, expected);
    CHECK(std::abs(mean) < 4.0 * std::sqrt(expected / n));
    CHECK(var == Approx(expected).epsilon(0.03));
  }
}
