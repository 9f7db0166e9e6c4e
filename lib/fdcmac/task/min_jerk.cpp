// Minimum-jerk quintic (lib/fdcmac/task/min_jerk.hpp).
#include "fdcmac/task/min_jerk.hpp"

namespace fdcmac {

ScalarReference min_jerk(double tau) {
  if (tau <= 0.0) return ScalarReference{0.0, 0.0, 0.0};
  if (tau >= 1.0) return ScalarReference{1.0, 0.0, 0.0};
  // NaN falls through both comparisons and propagates.
  const double t2 = tau * tau;
  const double t3 = t2 * tau;
  const double u = 1.0 - tau;
  ScalarReference r;
  r.s = t3 * (10.0 + tau * (-15.0 + 6.0 * tau));  // Horner form of 10τ³ − 15τ⁴ + 6τ⁵
  r.ds = 30.0 * t2 * u * u;
  r.dds = 60.0 * tau * u * (1.0 - 2.0 * tau);
  return r;
}

}  // namespace fdcmac
