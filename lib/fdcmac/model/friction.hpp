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

// τ_f,j = B_j q̇_j + F_c,j sgn(q̇_j), one joint.
template <class Vec>
double friction_torque(const FrictionParamsT<Vec>& f, double dq, Eigen::Index joint) {
  return f.viscous(joint) * dq + f.coulomb(joint) * friction_sign(dq, f.smoothing);
}

}  // namespace fdcmac
