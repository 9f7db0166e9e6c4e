// Arm: the plant, a two-link planar manipulator with point masses at the link ends (SPEC §1,
// thesis ch. 4.1): horizontal (no gravity) by default, vertical when ArmParams::gravity > 0.
// No friction (Plant adds it).
//
//   M(q) q̈ + F(q, q̇) q̇ + G(q) = τ                                      eq. 4.1.0.1 (+ G)
//   M(q) = [[p1 + p2 + 2 p3 c2,  p2 + p3 c2],
//           [p2 + p3 c2,         p2        ]]                           eq. 4.1.0.2
//   F(q, q̇) = [[h q̇2,  h q̇1 + h q̇2],
//              [-h q̇1, 0          ]]                                   eq. 4.1.0.3
//   p1 = (m1 + m2) L1²,  p2 = m2 L2²,  p3 = m2 L1 L2,  h = -p3 sin q2
//   G(q) = [p4 c1 + p5 c12,  p5 c12],  p4 = (m1 + m2) L1 g,  p5 = m2 L2 g
// (gravity g along −y of the plane of p = [L1 c1 + L2 c12, L1 s1 + L2 s12]; potential energy
// U = p4 s1 + p5 s12). With g = 0 every G term is skipped, so the horizontal arm's arithmetic
// is exactly that of the thesis.
//
// The parameters are fixed at construction (constant model); every member function is a pure
// function of its arguments. The hot ones (forward_dynamics, state_derivative, inverse_mass_matrix,
// bias_vector) are inline and take cos q2 / sin q2 from one sincos, remembered for the next call
// at the same q2 (trig_memo.hpp): they run four times per RK4 step and in the controller and
// the recorder at the same state.
#pragma once

#include <cmath>

#include "fdcmac/model/trig_memo.hpp"
#include "fdcmac/model/types.hpp"

namespace fdcmac {

// Physical parameters (Table 4.2 defaults). Masses in kg, lengths in m.
struct ArmParams {
  double m1 = 0.6;
  double m2 = 0.6;
  double l1 = 1.0;
  double l2 = 1.0;
  double gravity = 0.0;  // m/s², along −y; 0 = the thesis's horizontal arm
};

class Arm {
 public:
  // Throws std::invalid_argument naming the field if any parameter is not finite and > 0.
  explicit Arm(const ArmParams& p);

  const ArmParams& params() const { return params_; }
  double p1() const { return p1_; }
  double p2() const { return p2_; }
  double p3() const { return p3_; }
  double p4() const { return p4_; }  // (m1 + m2) L1 g, N·m
  double p5() const { return p5_; }  // m2 L2 g, N·m
  bool has_gravity() const { return p4_ != 0.0; }
  // The names the n-joint seam has (arm_dynamics.hpp), for the laws written once for both.
  static constexpr int joints() { return 2; }
  Vec2 gravity(const Vec2& q) const { return gravity_vector(q); }

  // M(q), symmetric positive definite for every q.  eq. 4.1.0.2
  Mat2 mass_matrix(const Vec2& q) const { return mass_matrix_c(sincos_memo(q(1)).cos); }

  // M(q)⁻¹ in closed form (adjugate / det). det M = p1 p2 − p3² cos² q2, which is ≥ p1 p2 − p3²
  // = m1 m2 L1² L2² > 0, so M is invertible everywhere and no pivoting is needed.
  Mat2 inverse_mass_matrix(const Vec2& q) const {
    return inverse_mass_matrix_c(sincos_memo(q(1)).cos);
  }

  // F(q, q̇), the Coriolis/centripetal matrix.  eq. 4.1.0.3
  Mat2 coriolis_matrix(const Vec2& q, const Vec2& dq) const;

  // V(q, q̇) = F(q, q̇) q̇.
  Vec2 coriolis_vector(const Vec2& q, const Vec2& dq) const {
    return coriolis_vector_s(std::sin(q(1)), dq);
  }

  // G(q), zero for the horizontal arm.
  Vec2 gravity_vector(const Vec2& q) const;

  // V + G: every torque the arm needs besides M q̈ (the "bias" torque).
  Vec2 bias_vector(const Vec2& q, const Vec2& dq) const {
    return bias_s(q, sincos_memo(q(1)).sin, dq);
  }

  // q̈ = M⁻¹ (τ − V − G).  eq. 4.1.0.1 solved for q̈
  Vec2 forward_dynamics(const Vec2& q, const Vec2& dq, const Vec2& tau) const {
    const SinCos t2 = sincos_memo(q(1));
    return inverse_mass_matrix_c(t2.cos) * (tau - bias_s(q, t2.sin, dq));
  }

  // τ = M q̈ + V + G.  eq. 4.1.0.1
  Vec2 inverse_dynamics(const Vec2& q, const Vec2& dq, const Vec2& ddq) const;

  // T = ½ q̇ᵀ M q̇.
  double kinetic_energy(const Vec2& q, const Vec2& dq) const;
  // U = p4 s1 + p5 s12 (zero for the horizontal arm).
  double potential_energy(const Vec2& q) const;

  // Plant state derivative for x = [q1 q2 q̇1 q̇2]: ẋ = [q̇; M⁻¹(τ − V − G)].
  Vec4 state_derivative(const Vec4& x, const Vec2& tau) const { return state_derivative(x, tau, sincos_memo(x(1))); }
  // The same with sin q2 and cos q2 given (t2; the plant's RK4 stages: trig_memo.hpp's sincos_near).
  Vec4 state_derivative(const Vec4& x, const Vec2& tau, const SinCos& t2) const {
    const Vec2 dq = x.tail<2>();
    Vec4 dx;
    dx.head<2>() = dq;
    dx.tail<2>() = inverse_mass_matrix_c(t2.cos) * (tau - bias_s(x.head<2>(), t2.sin, dq));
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

  Vec2 bias_s(const Vec2& q, double s2, const Vec2& dq) const {
    Vec2 b = coriolis_vector_s(s2, dq);
    if (p4_ != 0.0) b += gravity_vector(q);
    return b;
  }

  ArmParams params_;
  double p1_;
  double p2_;
  double p3_;
  double p4_;
  double p5_;
};

}  // namespace fdcmac
