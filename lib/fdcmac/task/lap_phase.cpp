// The phase of a closed curve over one lap (lib/fdcmac/task/lap_phase.hpp).
#include "fdcmac/task/lap_phase.hpp"

#include "fdcmac/task/min_jerk.hpp"

namespace fdcmac {

ScalarReference lap_phase(double tl, double period, LapTiming timing) {
  const double tau = tl / period;
  if (timing == LapTiming::constant_speed) return ScalarReference{tau, 1.0 / period, 0.0};
  const ScalarReference m = min_jerk(tau);
  return ScalarReference{m.s, m.ds / period, m.dds / (period * period)};
}

}  // namespace fdcmac
