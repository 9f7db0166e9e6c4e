// Arm: plant dynamics of the two-link planar arm (SPEC §1; eq. 4.1.0.1–4.1.0.3).
#include "fdcmac/model/arm.hpp"

#include <stdexcept>

#include <fmt/format.h>

namespace fdcmac {

namespace {

double checked_positive(double value, const char* field) {
  // `!(value > 0)` also rejects NaN, which compares false with everything.
  if (!std::isfinite(value) || !(value > 0.0)) {
    throw std::invalid_argument(
        fmt::format("Arm: ArmParams.{} must be finite and > 0, got {}", field, value));
  }
  return value;
}

}  // namespace

Arm::Arm(const ArmParams& p)
    : params_{checked_positive(p.m1, "m1"), checked_positive(p.m2, "m2"),
              checked_positive(p.l1, "l1"), checked_positive(p.l2, "l2"), p.gravity},
      p1_((p.m1 + p.m2) * p.l1 * p.l1),  // SPEC §1
      p2_(p.m2 * p.l2 * p.l2),
      p3_(p.m2 * p.l1 * p.l2),
      p4_((p.m1 + p.m2) * p.l1 * p.gravity),
      p5_(p.m2 * p.l2 * p.gravity) {
  if (!std::isfinite(p.gravity) || p.gravity < 0.0) {
    throw std::invalid_argument(fmt::format("Arm: ArmParams.gravity must be finite and >= 0, got {}", p.gravity));
  }
}

Vec2 Arm::gravity_vector(const Vec2& q) const {
  if (p4_ == 0.0) return Vec2::Zero();
  const double c12 = std::cos(q(0) + q(1));
  return Vec2(p4_ * std::cos(q(0)) + p5_ * c12, p5_ * c12);
}

double Arm::potential_energy(const Vec2& q) const {
  if (p4_ == 0.0) return 0.0;
  return p4_ * std::sin(q(0)) + p5_ * std::sin(q(0) + q(1));
}

Mat2 Arm::coriolis_matrix(const Vec2& q, const Vec2& dq) const {
  const double h = -p3_ * std::sin(q(1));
  Mat2 f;
  f << h * dq(1), h * dq(0) + h * dq(1),  // eq. 4.1.0.3
      -h * dq(0), 0.0;
  return f;
}

Vec2 Arm::inverse_dynamics(const Vec2& q, const Vec2& dq, const Vec2& ddq) const {
  const SinCos t2 = sincos_memo(q(1));
  return mass_matrix_c(t2.cos) * ddq + bias_s(q, t2.sin, dq);
}

double Arm::kinetic_energy(const Vec2& q, const Vec2& dq) const {
  return 0.5 * dq.dot(mass_matrix(q) * dq);
}

}  // namespace fdcmac
