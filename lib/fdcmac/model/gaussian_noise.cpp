#include "fdcmac/model/gaussian_noise.hpp"

#include <cmath>

#include "fdcmac/model/fast_sincos.hpp"
#include "fdcmac/model/types.hpp"

namespace fdcmac {

// Flattened: the engine's draw and fast_sincos inline here (out of line, the two draws' calls
// cost what fast_sincos saves).
[[gnu::flatten]] double GaussianNoise::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // Box–Muller: u1 ∈ (0, 1] so the log is finite. sin a and cos a by fast_sincos (within 2 ulp
  // of libm's for a ∈ [0, 2π), a third of its instructions; the sensor noise draws a pair a
  // joint each control step).
  const double u1 = 1.0 - uniform();
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  const SinCos a = fast_sincos(2.0 * kPi * u2);
  spare_ = r * a.sin;
  has_spare_ = true;
  return r * a.cos;
}

}  // namespace fdcmac
