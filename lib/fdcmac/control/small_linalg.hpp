// The small linear algebra of a forward-dynamics learner, one name per operation and one overload
// per arm model type (model/arm_model.hpp; docs/architecture.md, "One pipeline"): the thesis's
// two-link arm keeps its closed forms (the 2×2 adjugate, the 2×2 eigenvalue and determinant,
// the sincos-memo M⁻¹ of Arm), a chain of any n joints takes the factorisations (LDLᵀ, LLᵀ, LU).
// The generic code (control/forward_cmac_impl.hpp, sim/forward_model_score_impl.hpp) reads the
// same for both; the overload is chosen by the vector type, never by a joint-count branch.
//
// A symmetric n×n matrix is held by its upper triangle, row by row: (1,1), (1,2), …, (1,n),
// (2,2), …, (n,n) — for n = 2: m11, m12, m22, C_M's outputs (SPEC §5).
//
// The chain forms work on fixed-capacity, dynamic-size vectors (VecJ, MatJ: at most
// kSmallMaxJoints joints), so the per-step algebra allocates nothing.
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/LU>

#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/arm_dynamics.hpp"
#include "fdcmac/model/static_size.hpp"
#include "fdcmac/model/types.hpp"

namespace fdcmac {

// The most joints of a chain's fixed-capacity algebra: C_M's n(n+1)/2 outputs within a CMAC's
// kCmacMaxOutputs (control/forward_cmac.hpp checks it).
inline constexpr int kSmallMaxJoints = 7;
using VecJ = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kSmallMaxJoints, 1>;
using MatJ = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kSmallMaxJoints, kSmallMaxJoints>;

// Entries of the upper triangle of an n×n matrix, and the index of entry (i, j), 0 ≤ i ≤ j < n.
constexpr int upper_triangle_size(int joints) { return joints * (joints + 1) / 2; }
constexpr int upper_triangle_index(int i, int j, int joints) { return i * joints - i * (i - 1) / 2 + (j - i); }

// The symmetric matrix of an upper triangle (n×n).
inline MatJ symmetric_from_upper(const double* upper, int n) {
  MatJ m(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = i; j < n; ++j) m(i, j) = m(j, i) = upper[upper_triangle_index(i, j, n)];
  }
  return m;
}

// y = A x. Fixed sizes (the two-link law's 2×2 and 2×4): Eigen's product. The chain's
// fixed-capacity, dynamic-size matrices: y_i = Σ_j A(i, j) x_j in the order of j, written out
// (Eigen's dynamic-size product goes through its blocked kernel, which costs more at n ≤ 7 than
// the arithmetic).
template <int Rows, int Cols>
Eigen::Matrix<double, Rows, 1> times(const Eigen::Matrix<double, Rows, Cols>& a, const Eigen::Matrix<double, Cols, 1>& x) {
  return a * x;
}
namespace small_linalg_detail {
// y = A x at R rows and C columns known at compile time (0: read from `a`), column-major `a`.
template <int R, int C, class Y>
void times_at(const double* a, const double* x, Eigen::Index rows, Eigen::Index cols, Y& y) {
  const Eigen::Index r = R > 0 ? R : rows, c = C > 0 ? C : cols;
  FDCMAC_UNROLL
  for (Eigen::Index i = 0; i < r; ++i) {
    double s = 0.0;
    FDCMAC_UNROLL
    for (Eigen::Index j = 0; j < c; ++j) s += a[j * r + i] * x[j];
    y(i) = s;
  }
}
}  // namespace small_linalg_detail
// The chain's n × n and n × 2n (G1, G2, M̂⁻¹, (PB)ᵀ) at their sizes (with_static_size), others
// by the loops.
template <int MaxRows, int MaxCols>
Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, MaxRows, 1> times(
    const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, MaxRows, MaxCols>& a,
    const Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, MaxCols, 1>& x) {
  const Eigen::Index rows = a.rows(), cols = a.cols();
  Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, MaxRows, 1> y(rows);
  with_static_size(rows, [&](auto size) {
    constexpr int kR = decltype(size)::value;
    if constexpr (kR > 0 && kR <= MaxRows && kR <= MaxCols) {
      if (cols == kR) return small_linalg_detail::times_at<kR, kR>(a.data(), x.data(), rows, cols, y);
    }
    if constexpr (kR > 0 && kR <= MaxRows && 2 * kR <= MaxCols) {
      if (cols == 2 * kR) return small_linalg_detail::times_at<kR, 2 * kR>(a.data(), x.data(), rows, cols, y);
    }
    small_linalg_detail::times_at<0, 0>(a.data(), x.data(), rows, cols, y);
  });
  return y;
}

// Smallest eigenvalue of the symmetric [[a, b], [b, c]] (closed form).
inline double symmetric_2x2_min_eigenvalue(double a, double b, double c) {
  const double mean = 0.5 * (a + c);
  const double half_diff = 0.5 * (a - c);
  return mean - std::sqrt(half_diff * half_diff + b * b);
}

// x = S⁻¹ v for the symmetric positive definite S of `upper`. Two joints: the adjugate over the
// determinant (the thesis's arithmetic); n joints: LDLᵀ (unpivoted).
inline Vec2 spd_solve(const double* upper, const Vec2& v) {
  const double det = upper[0] * upper[2] - upper[1] * upper[1];
  return Vec2(upper[2] * v(0) - upper[1] * v(1), -upper[1] * v(0) + upper[0] * v(1)) / det;
}
namespace small_linalg_detail {
// spd_solve's LDLᵀ at a size N known at compile time (model/static_size.hpp; N = 0: n = v.size()).
template <int N>
VecJ ldlt_solve(const double* upper, const VecJ& v) {
  // LDLᵀ without pivoting, by hand (Eigen's pivoted LDLT took ~2.5k instructions at n = 6): S is
  // symmetric positive definite here (the projection keeps it so), and with projection `none` an
  // indefinite S with non-zero leading minors still factors. L is unit lower triangular, held in
  // l[i][k], k < i; D in d.
  constexpr int kCap = N > 0 ? N : kSmallMaxJoints;
  const int n = N > 0 ? N : std::min(static_cast<int>(v.size()), kCap);  // a VecJ holds at most kCap
  double l[kCap][kCap] = {};  // zeros: no read before its write, but the compiler cannot see that at N = 0
  double d[kCap] = {};
  FDCMAC_UNROLL
  for (int j = 0; j < n; ++j) {
    double dj = upper[upper_triangle_index(j, j, n)];
    FDCMAC_UNROLL
    for (int k = 0; k < j; ++k) dj -= l[j][k] * l[j][k] * d[k];
    d[j] = dj;
    FDCMAC_UNROLL
    for (int i = j + 1; i < n; ++i) {
      double s = upper[upper_triangle_index(j, i, n)];
      FDCMAC_UNROLL
      for (int k = 0; k < j; ++k) s -= l[i][k] * l[j][k] * d[k];
      l[i][j] = s / dj;
    }
  }
  double x[kCap];
  FDCMAC_UNROLL
  for (int i = 0; i < n; ++i) {  // L y = v
    x[i] = v(i);
    FDCMAC_UNROLL
    for (int k = 0; k < i; ++k) x[i] -= l[i][k] * x[k];
  }
  FDCMAC_UNROLL
  for (int i = 0; i < n; ++i) x[i] /= d[i];  // D z = y
  FDCMAC_UNROLL
  for (int back = 0; back < n; ++back) {     // Lᵀ x = z, i = n − 1 … 0
    const int i = n - 1 - back;
    FDCMAC_UNROLL
    for (int k = i + 1; k < n; ++k) x[i] -= l[k][i] * x[k];
  }
  return Eigen::Map<const VecJ>(x, n);
}

// min_eigenvalue_at_least's Cholesky of S − floor·I at a size N known at compile time.
template <int N>
bool cholesky_exists(const double* upper, int joints, double floor) {
  // Cholesky of S − floor·I by hand (its lower triangle in l), refusing at the first pivot ≤ 0.
  constexpr int kCap = N > 0 ? N : kSmallMaxJoints;
  const int n = N > 0 ? N : std::min(joints, kCap);  // a chain's algebra has at most kCap joints
  double l[kCap][kCap] = {};  // zeros: no read before its write, but the compiler cannot see that at N = 0
  FDCMAC_UNROLL
  for (int j = 0; j < n; ++j) {
    FDCMAC_UNROLL
    for (int i = j; i < n; ++i) {
      if (!std::isfinite(upper[upper_triangle_index(j, i, n)])) return false;
    }
  }
  FDCMAC_UNROLL
  for (int j = 0; j < n; ++j) {
    double d = upper[upper_triangle_index(j, j, n)] - floor;
    FDCMAC_UNROLL
    for (int k = 0; k < j; ++k) d -= l[j][k] * l[j][k];
    if (!(d > 0.0)) return false;
    const double ljj = std::sqrt(d);
    l[j][j] = ljj;
    FDCMAC_UNROLL
    for (int i = j + 1; i < n; ++i) {
      double s = upper[upper_triangle_index(j, i, n)];
      FDCMAC_UNROLL
      for (int k = 0; k < j; ++k) s -= l[i][k] * l[j][k];
      l[i][j] = s / ljj;
    }
  }
  return true;
}
}  // namespace small_linalg_detail

inline VecJ spd_solve(const double* upper, const VecJ& v) {
  return with_static_size(v.size(), [&](auto size) { return small_linalg_detail::ldlt_solve<decltype(size)::value>(upper, v); });
}

// Whether the least eigenvalue of the symmetric S of `upper` is at least `floor` (false for a
// non-finite S). The vector type chooses the form: Vec2 the closed form (λ_min ≥ floor), VecJ a
// Cholesky factorisation of S − floor·I (which exists iff λ_min > floor; every pivot > 0).
template <class Vec>
bool min_eigenvalue_at_least(const double* upper, int joints, double floor);
template <>
inline bool min_eigenvalue_at_least<Vec2>(const double* upper, int /*joints*/, double floor) {
  return symmetric_2x2_min_eigenvalue(upper[0], upper[1], upper[2]) >= floor;
}
template <>
inline bool min_eigenvalue_at_least<VecJ>(const double* upper, int joints, double floor) {
  return with_static_size(joints, [&](auto size) {
    return small_linalg_detail::cholesky_exists<decltype(size)::value>(upper, joints, floor);
  });
}

// |det S| of the symmetric S of `upper`: the 2×2 closed form, or an LU factorisation.
template <class Vec>
double abs_det(const double* upper, int joints);
template <>
inline double abs_det<Vec2>(const double* upper, int /*joints*/) {
  return std::abs(upper[0] * upper[2] - upper[1] * upper[1]);
}
template <>
inline double abs_det<VecJ>(const double* upper, int joints) {
  return std::abs(symmetric_from_upper(upper, joints).partialPivLu().determinant());
}

// The model's M⁻¹ at q. Arm: its adjugate with the sincos memo (model/arm.hpp). A chain: the
// model's own ArmDynamics::inverse_mass_matrix_into (a robot description's: from the Cholesky
// factor its forward dynamics use), into a fixed-capacity matrix.
inline Mat2 model_inverse_mass_matrix(const Arm& arm, const Vec2& q) { return arm.inverse_mass_matrix(q); }
inline MatJ model_inverse_mass_matrix(const ArmDynamics& arm, const VecX& q) {
  const auto n = q.size();
  MatJ m(n, n);
  arm.inverse_mass_matrix_into(q, m);
  return m;
}
// The model's bias V(q, q̇) + G(q).
inline Vec2 model_bias(const Arm& arm, const Vec2& q, const Vec2& dq) { return arm.bias_vector(q, dq); }
inline VecJ model_bias(const ArmDynamics& arm, const VecX& q, const VecX& dq) {
  VecJ bias(q.size());
  arm.bias_into(q, dq, bias);
  return bias;
}

}  // namespace fdcmac
