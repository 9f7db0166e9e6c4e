// SinusoidSum: s, ṡ, s̈ of a sum of sinusoids (lib/fdcmac/task/sinusoid_sum.hpp).
#include "fdcmac/task/sinusoid_sum.hpp"

#include <cmath>

namespace fdcmac {

ScalarReference SinusoidSum::at(double t) const {
  constexpr double kTwoPi = 6.283185307179586476925286766559;
  ScalarReference r;
  r.s = offset;
  for (const SinusoidTerm& term : terms) {
    const double w = kTwoPi * term.frequency;
    const double angle = w * t + term.phase;
    const double sn = std::sin(angle);
    const double cs = std::cos(angle);
    r.s += term.amplitude * sn;
    r.ds += term.amplitude * w * cs;
    r.dds -= term.amplitude * w * w * sn;
  }
  return r;
}

}  // namespace fdcmac
