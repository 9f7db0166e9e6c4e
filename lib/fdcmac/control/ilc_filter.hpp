// The Q-filter of iterative learning control (control/ilc.hpp): a zero-phase low-pass applied to
// one stored lap of feed-forward torque, one joint at a time. The lap is treated as one period of
// a periodic signal (the reference repeats every lap), so the filter wraps around the lap's ends:
// no edge transient, and a sinusoid with a whole number of periods per lap comes out scaled by
// the filter's real gain, with no phase shift:
//   moving_average (half-window m samples): y[i] = (1/(2m+1)) Σ_{k=−m…m} x[i+k],
//     gain D(ω) = sin((2m+1)ω/2) / ((2m+1) sin(ω/2))  (the Dirichlet kernel; ω in rad/sample)
//   butterworth (2nd order, cutoff fc, bilinear transform with the cutoff prewarped), run forward
//     then backward: gain |H(ω)|² = 1 / (1 + (tan(ω/2) / tan(π fc Tc))⁴), phase 0.
// Both have a symmetric impulse response. docs/ilc.md.
#pragma once

#include "fdcmac/model/types.hpp"

namespace fdcmac {

enum class QFilterKind { none, moving_average, butterworth };

struct QFilterSpec {
  QFilterKind kind = QFilterKind::none;
  int half_window = 0;     // moving_average: m, in samples (window 2m + 1)
  double cutoff = 0.0;     // butterworth: fc·Tc, cycles per sample, in (0, 0.5)
};

// Filters the periodic series x (one lap, any length ≥ 1) in place.
void apply_q_filter(const QFilterSpec& q, VecX& x);

}  // namespace fdcmac
