// Joint friction torque τ_f(q̇) = B q̇ + F_c sgn(q̇) (FrictionParams). It opposes motion:
// q̇ᵀ τ_f ≥ 0, so the unforced plant loses energy at the rate q̇ᵀ τ_f.
#pragma once

#include <cmath>

#include "fdcmac/model/plant_options.hpp"

namespace fdcmac {

inline double friction_sign(double v, double smoothing) {
  if (smoothing > 0.0) return std::tanh(v / smoothing);
  return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
}

inline Vec2 friction_torque(const FrictionParams& f, const Vec2& dq) {
  return Vec2(f.viscous(0) * dq(0) + f.coulomb(0) * friction_sign(dq(0), f.smoothing),
              f.viscous(1) * dq(1) + f.coulomb(1) * friction_sign(dq(1), f.smoothing));
}

}  // namespace fdcmac
