// Tests for fdcmac::min_jerk (lib/fdcmac/task/min_jerk.hpp): closed-form values, the boundary
// conditions of a rest-to-rest move, symmetry, finite differences and the clamping outside [0, 1].
#include "fdcmac/task/min_jerk.hpp"

#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

using Catch::Matchers::WithinAbs;
using fdcmac::min_jerk;
using fdcmac::ScalarReference;

TEST_CASE("min_jerk meets the rest-to-rest boundary conditions", "[task]") {
  const ScalarReference a = min_jerk(0.0);
  const ScalarReference b = min_jerk(1.0);
  CHECK(a.s == 0.0);
  CHECK(a.ds == 0.0);
  CHECK(a.dds == 0.0);
  CHECK(b.s == 1.0);
  CHECK(b.ds == 0.0);
  CHECK(b.dds == 0.0);
  // Just inside the ends the polynomial itself tends to the same values (C² joins).
  const double e = 1e-6;
  CHECK_THAT(min_jerk(e).s, WithinAbs(0.0, 1e-16));
  CHECK_THAT(min_jerk(e).ds, WithinAbs(0.0, 1e-10));
  CHECK_THAT(min_jerk(e).dds, WithinAbs(0.0, 1e-4));  // 60 τ near 0
  CHECK_THAT(min_jerk(1.0 - e).s, WithinAbs(1.0, 1e-14));  // measured 1.8e-15: ~8 ulps of the Horner sum near 1
  CHECK_THAT(min_jerk(1.0 - e).ds, WithinAbs(0.0, 1e-10));
  CHECK_THAT(min_jerk(1.0 - e).dds, WithinAbs(0.0, 1e-4));
}

TEST_CASE("min_jerk matches hand-computed values at the midpoint and quarter point", "[task]") {
  // τ = 1/2: s = 10/8 − 15/16 + 6/32 = 1/2; ds = 30/16 = 15/8 (the peak speed); dds = 0.
  const ScalarReference m = min_jerk(0.5);
  CHECK_THAT(m.s, WithinAbs(0.5, 1e-15));
  CHECK_THAT(m.ds, WithinAbs(1.875, 1e-15));
  CHECK_THAT(m.dds, WithinAbs(0.0, 1e-15));
  // τ = 1/4: s = 10/64 − 15/256 + 6/1024 = 106/1024; ds = 30·(1/16)(9/16) = 270/256;
  // dds = 60·(1/4)(3/4)(1/2) = 45/8.
  const ScalarReference q = min_jerk(0.25);
  CHECK_THAT(q.s, WithinAbs(106.0 / 1024.0, 1e-15));
  CHECK_THAT(q.ds, WithinAbs(270.0 / 256.0, 1e-15));
  CHECK_THAT(q.dds, WithinAbs(45.0 / 8.0, 1e-14));
}

TEST_CASE("min_jerk is point-symmetric about the midpoint", "[task]") {
  // s(1 − τ) = 1 − s(τ), ds even, dds odd about τ = 1/2.
  for (int i = 0; i <= 50; ++i) {
    const double tau = i / 50.0;
    CAPTURE(tau);
    const ScalarReference a = min_jerk(tau);
    const ScalarReference b = min_jerk(1.0 - tau);
    CHECK_THAT(a.s + b.s, WithinAbs(1.0, 1e-14));  // measured 1.4e-15: rounding of s near 1
    CHECK_THAT(a.ds - b.ds, WithinAbs(0.0, 1e-14));
    CHECK_THAT(a.dds + b.dds, WithinAbs(0.0, 1e-13));
  }
}

TEST_CASE("min_jerk derivatives agree with central differences", "[task]") {
  // Central differences with h = 1e-5: truncation ~h²·|s'''| ≈ 1e-10·60, rounding ~ε/h ≈ 1e-11;
  // bounds 1e-8 (first) and 1e-5 (second, rounding ε/h² ≈ 2e-6) are ~10× the measured error.
  const double h = 1e-5;
  for (int i = 1; i < 100; ++i) {
    const double tau = i / 100.0;
    CAPTURE(tau);
    const ScalarReference r = min_jerk(tau);
    const double fd1 = (min_jerk(tau + h).s - min_jerk(tau - h).s) / (2 * h);
    const double fd2 = (min_jerk(tau + h).ds - min_jerk(tau - h).ds) / (2 * h);
    const double fd2s = (min_jerk(tau + h).s - 2 * r.s + min_jerk(tau - h).s) / (h * h);
    CHECK_THAT(r.ds, WithinAbs(fd1, 1e-8));
    CHECK_THAT(r.dds, WithinAbs(fd2, 1e-8));
    CHECK_THAT(r.dds, WithinAbs(fd2s, 1e-4));
  }
}

TEST_CASE("min_jerk is monotone on [0, 1] and clamps outside", "[task]") {
  double last = -1.0;
  for (int i = 0; i <= 1000; ++i) {
    const ScalarReference r = min_jerk(i / 1000.0);
    CHECK(r.s >= last);
    CHECK(r.ds >= 0.0);
    last = r.s;
  }
  const ScalarReference before = min_jerk(-0.3);
  const ScalarReference after = min_jerk(2.5);
  CHECK(before.s == 0.0);
  CHECK(before.ds == 0.0);
  CHECK(before.dds == 0.0);
  CHECK(after.s == 1.0);
  CHECK(after.ds == 0.0);
  CHECK(after.dds == 0.0);
  CHECK(std::isnan(min_jerk(std::numeric_limits<double>::quiet_NaN()).s));
}
