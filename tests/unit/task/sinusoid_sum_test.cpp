// Tests for fdcmac::SinusoidSum (lib/fdcmac/task/sinusoid_sum.hpp): closed-form values,
// exact derivatives against central differences, and periodicity.
#include "fdcmac/task/sinusoid_sum.hpp"
#include "fdcmac/model/types.hpp"

#include <cmath>

#include <catch2/catch.hpp>

using Catch::Matchers::WithinAbs;
using fdcmac::ScalarReference;
using fdcmac::SinusoidSum;
using fdcmac::SinusoidTerm;
using fdcmac::kPi;

namespace {

SinusoidSum two_terms() {
  SinusoidSum sum;
  sum.offset = 0.3;
  sum.terms = {SinusoidTerm{0.5, 0.25, 0.1}, SinusoidTerm{0.2, 0.75, -1.2}};
  return sum;
}

}  // namespace

TEST_CASE("SinusoidSum with no terms is its offset", "[task]") {
  SinusoidSum sum;
  sum.offset = -0.7;
  const ScalarReference r = sum.at(3.2);
  CHECK(r.s == -0.7);
  CHECK(r.ds == 0.0);
  CHECK(r.dds == 0.0);
}

TEST_CASE("SinusoidSum of one term matches its closed form at quarter periods", "[task]") {
  // A sin(2π f t), f = 0.5 Hz (period 2 s), A = 2: at t = 0: s = 0, ṡ = A ω = 2π;
  // at t = 0.5 s (quarter period): s = A, ṡ = 0, s̈ = −A ω² = −2π².
  SinusoidSum sum;
  sum.terms = {SinusoidTerm{2.0, 0.5, 0.0}};
  const ScalarReference a = sum.at(0.0);
  CHECK_THAT(a.s, WithinAbs(0.0, 1e-15));
  CHECK_THAT(a.ds, WithinAbs(2.0 * kPi, 1e-14));
  CHECK_THAT(a.dds, WithinAbs(0.0, 1e-15));
  const ScalarReference b = sum.at(0.5);
  CHECK_THAT(b.s, WithinAbs(2.0, 1e-15));
  CHECK_THAT(b.ds, WithinAbs(0.0, 1e-14));
  CHECK_THAT(b.dds, WithinAbs(-2.0 * kPi * kPi, 1e-13));
  // A phase of π/2 turns the sine into a cosine.
  sum.terms[0].phase = kPi / 2;
  CHECK_THAT(sum.at(0.0).s, WithinAbs(2.0, 1e-15));
}

TEST_CASE("SinusoidSum derivatives agree with central differences", "[task]") {
  // h = 1e-5: truncation h²·|s'''| ≲ 1e-10·30, rounding ε/h ≈ 1e-11; bound 1e-8 is ~10× above.
  const SinusoidSum sum = two_terms();
  const double h = 1e-5;
  for (int i = 0; i < 60; ++i) {
    const double t = 0.37 * i;
    CAPTURE(t);
    const ScalarReference r = sum.at(t);
    CHECK_THAT(r.ds, WithinAbs((sum.at(t + h).s - sum.at(t - h).s) / (2 * h), 1e-8));
    CHECK_THAT(r.dds, WithinAbs((sum.at(t + h).ds - sum.at(t - h).ds) / (2 * h), 1e-8));
  }
}

TEST_CASE("SinusoidSum repeats with the common period of its terms", "[task]") {
  // 0.25 Hz and 0.75 Hz: common period 4 s.
  const SinusoidSum sum = two_terms();
  for (int i = 0; i < 20; ++i) {
    const double t = 0.21 * i;
    CAPTURE(t);
    const ScalarReference a = sum.at(t);
    const ScalarReference b = sum.at(t + 4.0);
    CHECK_THAT(b.s, WithinAbs(a.s, 1e-13));
    CHECK_THAT(b.ds, WithinAbs(a.ds, 1e-13));
    CHECK_THAT(b.dds, WithinAbs(a.dds, 1e-12));
  }
}
