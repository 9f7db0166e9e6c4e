// sin x and cos x, remembered (per thread) for the next call with the same argument, bit for
// bit. In one plant step the elbow angle q2 of the current state is evaluated three times — by
// the controller's model (g, or the computed torque), by the recorder's true model and by the
// first RK4 stage — and one sincos now serves all three. The values are fast_sincos's
// (model/fast_sincos.hpp: within 2 ulp of std::sin and std::cos, ≈ 45 instructions instead of
// libm's ≈ 125 and a call), a pure function of the argument, so remembering them changes nothing.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

#include "fdcmac/model/fast_sincos.hpp"  // SinCos

namespace fdcmac {

inline SinCos sincos_memo(double x) {
  struct Memo {
    std::uint64_t bits = 0;
    bool valid = false;
    SinCos value;
  };
  thread_local Memo memo;
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  if (!memo.valid || bits != memo.bits) {
    memo.value = fast_sincos(x);
    memo.bits = bits;
    memo.valid = true;
  }
  return memo.value;
}

// sin x and cos x from their values at a nearby x0 (|x − x0| ≤ 1/64), by the angle-sum identities
//   sin x = s0 + (s0 (cos d − 1) + c0 sin d),   cos x = c0 + (c0 (cos d − 1) − s0 sin d),   d = x − x0,
// with sin d and cos d − 1 from their Taylor series to d⁹ and d⁸ (the first omitted terms, d¹¹/11!
// and d¹⁰/10!, are below 2⁻⁸⁰ of d and of d²), so the result is within a few units in the last
// place of std::sin and std::cos (tests/unit/model/trig_memo_test.cpp). d = 0 returns the values at x0 as
// they are; a farther or non-finite x calls sincos_memo. For the RK4 stages of one plant step,
// whose elbow angles differ from the step's start by dt/2 · q̇ or dt · q̇: one sincos then serves
// the four stages.
inline SinCos sincos_near(double x, double x0, const SinCos& at_x0) {
  const double d = x - x0;
  if (d == 0.0) return at_x0;
  if (!(std::abs(d) <= 0.015625)) return sincos_memo(x);
  const double d2 = d * d;
  const double sin_d = d + d * d2 * (-1.0 / 6.0 + d2 * (1.0 / 120.0 + d2 * (-1.0 / 5040.0 + d2 * (1.0 / 362880.0))));
  const double cos_d_m1 = d2 * (-0.5 + d2 * (1.0 / 24.0 + d2 * (-1.0 / 720.0 + d2 * (1.0 / 40320.0))));
  SinCos t;
  t.sin = at_x0.sin + (at_x0.sin * cos_d_m1 + at_x0.cos * sin_d);
  t.cos = at_x0.cos + (at_x0.cos * cos_d_m1 - at_x0.sin * sin_d);
  return t;
}

}  // namespace fdcmac
