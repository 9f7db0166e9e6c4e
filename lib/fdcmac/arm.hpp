// Arm: the plant, a horizontal two-link planar manipulator with point masses at the link ends
// (SPEC §1, thesis ch. 4.1). No gravity, no friction.
//
//   M(q) q̈ + F(q, q̇) q̇ = τ                                             eq. 4.1.0.1
//   M(q) = [[p1 + p2 + 2 p3 c2,  p2 + p3 c2],
//           [p2 + p3 c2,         p2        ]]                           eq. 4.1.0.2
//   F(q, q̇) = [[h q̇2,  h q̇1 + h q̇2],
//              [-h q̇1, 0          ]]                                   eq. 4.1.0.3
//   p1 = (m1 + m2) L1²,  p2 = m2 L2²,  p3 = m2 L1 L2,  h = -p3 sin q2
//
// The parameters are fixed at construction (constant model); every member function is a pure
// function of its arguments. The hot ones (forward_dynamics, state_derivative) are inline and
// evaluate cos q2 / sin q2 once: they run four times per RK4 step.
#pragma once

#include <cmath>

#include "fdcmac/types.hpp"

namespace fdcmac {

// Physical parameters (Table 4.2 defaults). Masses in kg, lengths in m.
struct ArmParams {
  double m1 = 0.6;
  double m2 = 0.6;
  double l1 = 1.0;
  double l2 = 1.0;
};

class Arm {
 public:
  // Throws std::invalid_argument naming the field if any parameter is not finite and > 0.
  explicit Arm(const ArmParams& p);

  const ArmParams& params() const { return params_; }
  double p1() const { return p1_; }
  double p2() const { return p2_; }
  double p3() const { return p3_; }

  // M(q), symmetric positive definite for every q.  eq. 4.1.0.2
  Mat2 mass_matrix(const Vec2& q) const { return mass_matrix_c(std::cos(q(1))); }

  // M(q)⁻¹ in closed form (adjugate / det). det M = p1 p2 − p3² cos² q2, which is ≥ p1 p2 − p3²
  // = m1 m2 L1² L2² > 0, so M is invertible everywhere and no pivoting is needed.
  Mat2 inverse_mass_matrix(const Vec2& q) const {
    return inverse_mass_matrix_c(std::cos(q(1)));
  }

  // F(q, q̇), the Coriolis/centripetal matrix.  eq. 4.1.0.3
  Mat2 coriolis_matrix(const Vec2& q, const Vec2& dq) const;

  // V(q, q̇) = F(q, q̇) q̇.
  Vec2 coriolis_vector(const Vec2& q, const Vec2& dq) const {
    return coriolis_vector_s(std::sin(q(1)), dq);
  }

  // q̈ = M⁻¹ (τ − V).  eq. 4.1.0.1 solved for q̈
  Vec2 forward_dynamics(const Vec2& q, const Vec2& dq, const Vec2& tau) const {
    const double c2 = std::cos(q(1));
    const double s2 = std::sin(q(1));
    return inverse_mass_matrix_c(c2) * (tau - coriolis_vector_s(s2, dq));
  }

  // τ = M q̈ + V.  eq. 4.1.0.1
  Vec2 inverse_dynamics(const Vec2& q, const Vec2& dq, const Vec2& ddq) const;

  // T = ½ q̇ᵀ M q̇ (the only energy: the arm is horizontal).
  double kinetic_energy(const Vec2& q, const Vec2& dq) const;

  // Plant state derivative for x = [q1 q2 q̇1 q̇2]: ẋ = [q̇; M⁻¹(τ − V)].
  Vec4 state_derivative(const Vec4& x, const Vec2& tau) const {
    const Vec2 dq = x.tail<2>();
    const double c2 = std::cos(x(1));
    const double s2 = std::sin(x(1));
    Vec4 dx;
    dx.head<2>() = dq;
    dx.tail<2>() = inverse_mass_matrix_c(c2) * (tau - coriolis_vector_s(s2, dq));
    return dx;
  }

 private:
  // Helpers taking the already evaluated cos q2 / sin q2, so callers evaluate each once.
  Mat2 mass_matrix_c(double c2) const {
    const double m12 = p2_ + p3_ * c2;
    Mat2 m;
    m << p1_ + p2_ + 2.0 * p3_ * c2, m12,  // eq. 4.1.0.2
        m12, p2_;
    return m;
  }

  Mat2 inverse_mass_matrix_c(double c2) const {
    const double m11 = p1_ + p2_ + 2.0 * p3_ * c2;
    const double m12 = p2_ + p3_ * c2;
    // p1 p2 − p3² c² rather than m11 m22 − m12²: same value, no cancellation between two
    // large products when the arm is nearly folded.
    const double inv_det = 1.0 / (p1_ * p2_ - p3_ * p3_ * c2 * c2);
    Mat2 minv;
    minv << p2_ * inv_det, -m12 * inv_det,
        -m12 * inv_det, m11 * inv_det;
    return minv;
  }

  // V = F q̇ expanded: [h (2 q̇1 q̇2 + q̇2²), −h q̇1²] with h = −p3 sin q2.  eq. 4.1.0.3
  Vec2 coriolis_vector_s(double s2, const Vec2& dq) const {
    const double h = -p3_ * s2;
    return Vec2(h * dq(1) * (2.0 * dq(0) + dq(1)), -h * dq(0) * dq(0));
  }

  ArmParams params_;
  double p1_;
  double p2_;
  double p3_;
};

}  // namespace fdcmac
