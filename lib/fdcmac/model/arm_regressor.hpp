// The arm's dynamics written linear in its parameters (thesis Property 2; Slotine & Li 1987):
//
//   Y(q, q̇, v, a) θ = M(q) a + F(q, q̇) v  (+ G(q) when the arm has gravity)
//
// with θ = [p1, p2, p3] (horizontal arm) or [p1, p2, p3, p4, p5] (with gravity), arm.hpp's
// p1 = (m1+m2) L1², p2 = m2 L2², p3 = m2 L1 L2 (kg·m²), p4 = (m1+m2) L1 g, p5 = m2 L2 g (N·m).
// From eq. 4.1.0.2–3 (c2 = cos q2, s2 = sin q2, c1 = cos q1, c12 = cos(q1+q2)):
//
//   Y = [[a1,  a1 + a2,  2 c2 a1 + c2 a2 − s2 (q̇2 v1 + (q̇1 + q̇2) v2),  c1,  c12],
//        [0,   a1 + a2,  c2 a1 + s2 q̇1 v1,                              0,   c12]]
//
// v = q̇, a = q̈ gives the inverse dynamics; Slotine–Li uses v = q̇r, a = q̈r. The matrices of a
// parameter estimate θ̂ (M̂, F̂, Ĝ) follow from the same columns.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/types.hpp"

namespace fdcmac {

inline constexpr int kArmParametersMax = 5;
// θ: 3 or 5 entries; Y: 2×3 or 2×5. Fixed maximum sizes, so no heap allocation.
using ArmParameters = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kArmParametersMax, 1>;
using ArmRegressor = Eigen::Matrix<double, 2, Eigen::Dynamic, 0, 2, kArmParametersMax>;

// 5 with gravity, else 3.
inline int arm_parameter_count(bool gravity) { return gravity ? 5 : 3; }

// Y(q, q̇, v, a): 2×5 with gravity, else 2×3.
ArmRegressor arm_regressor(const Vec2& q, const Vec2& dq, const Vec2& v, const Vec2& a, bool gravity);

// θ of an arm: [p1, p2, p3] or, when arm.has_gravity(), [p1, p2, p3, p4, p5].
ArmParameters arm_parameters(const Arm& arm);

// M(q), F(q, q̇) and G(q) of a parameter vector θ (3 or 5 entries; G = 0 for 3).
Mat2 mass_matrix_of(const ArmParameters& theta, const Vec2& q);
Mat2 coriolis_matrix_of(const ArmParameters& theta, const Vec2& q, const Vec2& dq);
Vec2 gravity_vector_of(const ArmParameters& theta, const Vec2& q);

// A column of a parameter estimate θ̂ (control/parameter_estimate.hpp): its name with the unit
// and the unit as docs/outputs.md shows it.
struct EstimateColumn {
  std::string name;
  std::string unit;
};
// The column of the estimate of parameter `parameter`, a name ending in its unit (p1_kg_m2,
// p4_N_m, seg_m_kg, seg_mcx_kg_m): "_hat" before the unit (p1_hat_kg_m2) and the unit as shown
// (kg·m²). Throws std::logic_error for a name without one of the units kg, kg_m, kg_m2, N_m.
EstimateColumn estimate_column(const std::string& parameter);

// The closed form as the regressor of the adaptive laws written once for every arm
// (control/slotine_li.hpp); a chain's is ChainRegressor (arm_regressor_chain.hpp), with the same
// members.
class ClosedFormRegressor {
 public:
  using Theta = ArmParameters;
  using Matrix = ArmRegressor;

  // The gravity columns p4, p5 when `model` has gravity.
  explicit ClosedFormRegressor(const Arm& model);

  static constexpr int joints() { return 2; }
  int parameters() const { return static_cast<int>(theta0_.size()); }
  // θ of `model`: arm_parameters(model).
  const ArmParameters& parameters_of_arm() const { return theta0_; }
  // θ̂'s columns: p1_hat_kg_m2 … p3_hat_kg_m2, p4_hat_N_m, p5_hat_N_m.
  const std::vector<EstimateColumn>& estimate_columns() const { return columns_; }
  static const char* estimate_doc() { return "[p1, p2, p3 (, p4, p5)]"; }
  // p1 … p5 are no masses.
  static std::optional<double> total_mass(const ArmParameters& /*theta*/) { return std::nullopt; }

  ArmRegressor operator()(const Vec2& q, const Vec2& dq, const Vec2& v, const Vec2& a) const {
    return arm_regressor(q, dq, v, a, gravity_);
  }

 private:
  bool gravity_;
  ArmParameters theta0_;
  std::vector<EstimateColumn> columns_;
};

}  // namespace fdcmac
