// Arm: plant dynamics of the two-link planar arm (SPEC §1; eq. 4.1.0.1–4.1.0.3).
#include "fdcmac/arm.hpp"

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
              checked_positive(p.l1, "l1"), checked_positive(p.l2, "l2")},
      p1_((p.m1 + p.m2) * p.l1 * p.l1),  // SPEC §1
      p2_(p.m2 * p.l2 * p.l2),
      p3_(p.m2 * p.l1 * p.l2) {}

Mat2 Arm::coriolis_matrix(const Vec2& q, const Vec2& dq) const {
  const double h = -p3_ * std::sin(q(1));
  Mat2 f;
  f << h * dq(1), h * dq(0) + h * dq(1),  // eq. 4.1.0.3
      -h * dq(0), 0.0;
  return f;
}

Vec2 Arm::inverse_dynamics(const Vec2& q, const Vec2& dq, const Vec2& ddq) const {
  return mass_matrix_c(std::cos(q(1))) * ddq + coriolis_vector_s(std::sin(q(1)), dq);
}

double Arm::kinetic_energy(const Vec2& q, const Vec2& dq) const {
  return 0.5 * dq.dot(mass_matrix(q) * dq);
}

}  // namespace fdcmac
