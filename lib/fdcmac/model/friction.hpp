// Joint friction torque τ_f(q̇) = B q̇ + F_c sgn(q̇) (FrictionParams). It opposes motion:
// q̇ᵀ τ_f ≥ 0, so the unforced plant loses energy at the rate q̇ᵀ τ_f.
#pragma once

#include <cmath>

#include "fdcmac/model/plant_options.hpp"

namespace fdcmac {

// tanh x within 1.5 ulp of the exact value from 0.55 on, libm's tanh below (≈ 2 ulp;
// tests/unit/model/friction_test.cpp measures both against long double's tanhl over the whole
// range of doubles), at about a third of libm's cost where the friction runs: for |x| ≥ 0.55
// (tanh x ≥ 0.5), (1 − t)/(1 + t) with t = e^{−2|x|} < 1/3 (exp is cheaper than the expm1 libm's
// tanh takes, and 1 − t loses no digits there); below, where 1 − t would cancel, libm's tanh; from
// 20 on exactly ±1 (1 − tanh 20 ≈ 8e-18 < 2⁻⁵⁴, half an ulp of 1).
inline double smooth_sign(double x) {
  const double a = std::abs(x);
  if (!(a >= 0.55)) return std::tanh(x);  // NaN too
  if (a >= 20.0) return std::copysign(1.0, x);
  const double t = std::exp(-2.0 * a);
  return std::copysign((1.0 - t) / (1.0 + t), x);
}

inline double friction_sign(double v, double smoothing) {
  if (smoothing > 0.0) return smooth_sign(v / smoothing);
  return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
}

// τ_f,j = B_j q̇_j + F_c,j sgn(q̇_j), one joint.
template <class Vec>
double friction_torque(const FrictionParamsT<Vec>& f, double dq, Eigen::Index joint) {
  return f.viscous(joint) * dq + f.coulomb(joint) * friction_sign(dq, f.smoothing);
}

}  // namespace fdcmac
