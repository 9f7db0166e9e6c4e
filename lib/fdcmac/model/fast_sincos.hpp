// sin x and cos x together in about 40 instructions (glibc's sincos: ~110 and a call), for the
// per-step placements of the n-joint chain (model/rigid_body_chain.cpp, urdf_arm_regressor.cpp)
// and the two-link arm's sincos memo of q2 and tool position's q1 (trig_memo.hpp, arm_kinematics.hpp):
// x = n π/2 + r with |r| ≤ π/4 (Cody–Waite: π/2 in four parts, the first three of 33 bits, so
// each n·part is exact for |n| < 2²⁰), then sin r and cos r by the minimax polynomials of fdlibm's
// __kernel_sin and __kernel_cos (coefficients from fdlibm, Copyright (C) 1993 by Sun
// Microsystems, Inc.: "Permission to use, copy, modify, and distribute this software is freely
// granted, provided that this notice is preserved"), the quadrant by n mod 4. Within 2 ulp of
// the correctly rounded values for |x| < 1e5 (tests/unit/model/fast_sincos_test.cpp checks it against
// libm); |x| ≥ 1e5, infinities and NaN go to std::sin and std::cos. Plain IEEE double
// arithmetic in a fixed order, so the same bits on every machine (no libm version in them).
#pragma once

#include <cmath>

namespace fdcmac {

struct SinCos {
  double sin = 0.0, cos = 1.0;
};

inline SinCos fast_sincos(double x) {
  if (!(std::abs(x) < 1e5)) return {std::sin(x), std::cos(x)};
  // |x| < 2⁻²⁷: sin x rounds to x and cos x to 1 (fdlibm's __kernel_sin and __kernel_cos return
  // them there too), the polynomials below give the same values; only x = −0 needs this, whose
  // sine is −0, where r + z·r·(…) gives +0.
  if (std::abs(x) < 0x1p-27) return {x, 1.0};
  constexpr double kInvPio2 = 6.36619772367581382433e-01;
  constexpr double kPio2_1 = 1.57079632673412561417e+00;   // the first 33 bits of π/2
  constexpr double kPio2_2 = 6.07710050630396597660e-11;   // the next 33
  constexpr double kPio2_3 = 2.02226624871116645580e-21;   // the next 33
  constexpr double kPio2_3t = 8.47842766036889956997e-32;  // π/2 − the three above
  constexpr double kToInt = 6755399441055744.0;             // 1.5·2⁵²: adding it rounds to an integer
  const double nd = (x * kInvPio2 + kToInt) - kToInt;       // round(x·2/π), |nd| < 2¹⁷
  const double r = (((x - nd * kPio2_1) - nd * kPio2_2) - nd * kPio2_3) - nd * kPio2_3t;
  const double z = r * r;
  const double w = z * z;
  // fdlibm __kernel_sin(r, 0, 0) and __kernel_cos(r, 0).
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03, S3 = -1.98412698298579493134e-04,
                   S4 = 2.75573137070700676789e-06, S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03, C3 = 2.48015872894767294178e-05,
                   C4 = -2.75573143513906633035e-07, C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  const double ps = S2 + z * (S3 + z * S4) + z * w * (S5 + z * S6);
  const double sin_r = r + z * r * (S1 + z * ps);
  const double pc = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
  const double hz = 0.5 * z;
  const double one_minus_hz = 1.0 - hz;
  const double cos_r = one_minus_hz + (((1.0 - one_minus_hz) - hz) + z * pc);
  switch (static_cast<long>(nd) & 3) {
    case 0: return {sin_r, cos_r};
    case 1: return {cos_r, -sin_r};
    case 2: return {-sin_r, -cos_r};
    default: return {-cos_r, sin_r};
  }
}

}  // namespace fdcmac
