// The regressor of a serial chain behind the seam ArmDynamics, for the adaptive laws written once
// for every arm (control/slotine_li.hpp): Y(q, q̇, v, a) θ = M(q) a + C(q, q̇) v + G(q) with θ the
// 10 inertial parameters of every segment (UrdfArm::Regressor, model/urdf_arm.hpp: mass, first
// moments m·c, inertia about the segment frame's origin), built numerically from the robot
// description. The same interface as the closed form's (ClosedFormRegressor, arm_regressor.hpp).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fdcmac/model/arm_dynamics.hpp"
#include "fdcmac/model/arm_regressor.hpp"
#include "fdcmac/model/urdf_arm.hpp"

namespace fdcmac {

class ChainRegressor {
 public:
  using Theta = VecX;
  using Matrix = MatX;
  static constexpr int kPerSegment = UrdfArm::Regressor::kPerSegment;

  // Throws std::invalid_argument unless `model` is a chain from a robot description (UrdfArm):
  // the only ArmDynamics whose inertial parameters are known one by one.
  explicit ChainRegressor(const ArmDynamics& model);
  explicit ChainRegressor(UrdfArm::Regressor regressor);

  int joints() const { return regressor_.joints(); }
  int parameters() const { return regressor_.parameters(); }
  // θ of the arm the regressor was built from (payload included).
  const VecX& parameters_of_arm() const { return regressor_.parameters_of_arm(); }
  // θ̂'s columns: "<segment>_m_hat_kg", "<segment>_mcx_hat_kg_m", …, "<segment>_izz_hat_kg_m2".
  const std::vector<EstimateColumn>& estimate_columns() const { return columns_; }
  static const char* estimate_doc() { return "[m, m·c, I about the frame] of every segment"; }
  // Σ of the segments' masses in θ (every 10th entry from the first).
  static std::optional<double> total_mass(const VecX& theta);

  // Y(q, q̇, v, a) into this regressor's workspace (valid until the next call): nothing allocated
  // per step.
  const MatX& operator()(const VecX& q, const VecX& dq, const VecX& v, const VecX& a) const {
    regressor_(q, dq, v, a, y_);
    return y_;
  }

 private:
  UrdfArm::Regressor regressor_;
  mutable MatX y_;
  std::vector<EstimateColumn> columns_;
};

}  // namespace fdcmac
