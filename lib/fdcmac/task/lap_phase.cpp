// The phase of a closed curve over one lap (lib/fdcmac/task/lap_phase.hpp).
#include "fdcmac/task/lap_phase.hpp"

#include "fdcmac/model/types.hpp"
#include "fdcmac/task/min_jerk.hpp"

namespace fdcmac {

ScalarReference lap_phase(double tl, double period, LapTiming timing) {
  const double tau = tl / period;
  if (timing == LapTiming::constant_speed) return ScalarReference{tau, 1.0 / period, 0.0};
  const ScalarReference m = min_jerk(tau);
  return ScalarReference{m.s, m.ds / period, m.dds / (period * period)};
}

ScalarReference lap_angle(double tl, double period, LapTiming timing, double start_angle, bool counter_clockwise) {
  const double turn = counter_clockwise ? 2.0 * kPi : -2.0 * kPi;
  const ScalarReference sigma = lap_phase(tl, period, timing);
  return ScalarReference{start_angle + turn * sigma.s, turn * sigma.ds, turn * sigma.dds};
}

}  // namespace fdcmac
