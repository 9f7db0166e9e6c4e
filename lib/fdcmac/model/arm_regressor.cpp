#include "fdcmac/model/arm_regressor.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace fdcmac {

ArmRegressor arm_regressor(const Vec2& q, const Vec2& dq, const Vec2& v, const Vec2& a, bool gravity) {
  const double c2 = std::cos(q(1)), s2 = std::sin(q(1));
  ArmRegressor y(2, arm_parameter_count(gravity));
  // p1: M11 ∋ p1.  p2: every M entry ∋ p2.  p3: M ∋ p3 c2 terms, F = −p3 s2 [[q̇2, q̇1+q̇2], [−q̇1, 0]].
  y(0, 0) = a(0);
  y(1, 0) = 0.0;
  y(0, 1) = a(0) + a(1);
  y(1, 1) = a(0) + a(1);
  y(0, 2) = 2.0 * c2 * a(0) + c2 * a(1) - s2 * (dq(1) * v(0) + (dq(0) + dq(1)) * v(1));
  y(1, 2) = c2 * a(0) + s2 * dq(0) * v(0);
  if (gravity) {
    // G = [p4 c1 + p5 c12, p5 c12]
    const double c12 = std::cos(q(0) + q(1));
    y(0, 3) = std::cos(q(0));
    y(1, 3) = 0.0;
    y(0, 4) = c12;
    y(1, 4) = c12;
  }
  return y;
}

ArmParameters arm_parameters(const Arm& arm) {
  ArmParameters theta(arm_parameter_count(arm.has_gravity()));
  theta(0) = arm.p1();
  theta(1) = arm.p2();
  theta(2) = arm.p3();
  if (arm.has_gravity()) {
    theta(3) = arm.p4();
    theta(4) = arm.p5();
  }
  return theta;
}

Mat2 mass_matrix_of(const ArmParameters& theta, const Vec2& q) {
  const double c2 = std::cos(q(1));
  const double m12 = theta(1) + theta(2) * c2;
  Mat2 m;
  m << theta(0) + theta(1) + 2.0 * theta(2) * c2, m12,  // eq. 4.1.0.2
      m12, theta(1);
  return m;
}

Mat2 coriolis_matrix_of(const ArmParameters& theta, const Vec2& q, const Vec2& dq) {
  const double h = -theta(2) * std::sin(q(1));
  Mat2 f;
  f << h * dq(1), h * (dq(0) + dq(1)),  // eq. 4.1.0.3
      -h * dq(0), 0.0;
  return f;
}

Vec2 gravity_vector_of(const ArmParameters& theta, const Vec2& q) {
  if (theta.size() < 5) return Vec2::Zero();
  const double c12 = std::cos(q(0) + q(1));
  return Vec2(theta(3) * std::cos(q(0)) + theta(4) * c12, theta(4) * c12);
}

EstimateColumn estimate_column(const std::string& parameter) {
  static const std::array<std::pair<std::string, const char*>, 4> units{
      {{"_kg_m2", "kg·m²"}, {"_kg_m", "kg·m"}, {"_kg", "kg"}, {"_N_m", "N·m"}}};
  for (const auto& [suffix, unit] : units) {
    const std::size_t stem = parameter.size() - std::min(parameter.size(), suffix.size());
    if (stem > 0 && parameter.compare(stem, suffix.size(), suffix) == 0) return {parameter.substr(0, stem) + "_hat" + suffix, unit};
  }
  throw std::logic_error("estimate_column: parameter name without a unit: " + parameter);
}

ClosedFormRegressor::ClosedFormRegressor(const Arm& model) : gravity_(model.has_gravity()), theta0_(arm_parameters(model)) {
  static const char* const names[kArmParametersMax] = {"p1_kg_m2", "p2_kg_m2", "p3_kg_m2", "p4_N_m", "p5_N_m"};
  for (int k = 0; k < parameters(); ++k) columns_.push_back(estimate_column(names[k]));
}

}  // namespace fdcmac
