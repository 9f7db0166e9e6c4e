// The regressor of a serial chain behind the seam ArmDynamics, for the adaptive laws written once
// for every arm (control/slotine_li.hpp), built numerically from the robot description
// (model/urdf_arm_regressor.cpp). The same interface as the closed form's (ClosedFormRegressor,
// arm_regressor.hpp). 10 inertial parameters per segment s of the chain, in the segment's frame,
//   θ_s = [m, m·cx, m·cy, m·cz, Ixx, Ixy, Ixz, Iyy, Iyz, Izz]   (kg, kg·m, kg·m²)
// with I the rotational inertia about the segment frame's origin (not the COM), so the
// dynamics are linear in θ, and with the Christoffel C (Ṁ − 2C skew):
//   Y(q, q̇, v, a) θ = M(q) a + C(q, q̇) v + G(q),
// C(q, q̇) v the symmetric bilinear form of the velocity terms V (q̈ = 0, no gravity):
//   C(q, q̇) v = ¼ [V(q, q̇ + v) − V(q, q̇ − v)].
// UrdfArm::regressor(): one Newton–Euler recursion in the inertial parameters per call (O(n)
// passes over the segments). UrdfArm::regressor_kdl(): the same Y column by column, column k the
// inverse dynamics of the chain whose only inertia is the unit parameter e_k by KDL's RNE, C by
// the polarisation above: three RNE passes per column, 30 per segment per call; the recursion's
// oracle in the tests. Not thread-safe (workspaces).
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fdcmac/model/arm_dynamics.hpp"
#include "fdcmac/model/arm_regressor.hpp"
#include "fdcmac/model/types.hpp"

namespace fdcmac {

class ChainRegressor {
 public:
  using Theta = VecX;
  using Matrix = MatX;
  static constexpr int kPerSegment = 10;  // inertial parameters of a segment

  // UrdfArm::regressor() of `model`. Throws std::invalid_argument unless `model` is a chain from
  // a robot description (UrdfArm): the only ArmDynamics whose inertial parameters are known one
  // by one.
  explicit ChainRegressor(const ArmDynamics& model);
  ChainRegressor(ChainRegressor&&) noexcept;
  ~ChainRegressor();

  int joints() const;
  int parameters() const;  // 10 × segments
  // θ of the arm the regressor was built from (payload included).
  const VecX& parameters_of_arm() const;
  // "seg2_m_kg", "seg2_mcx_kg_m", …, "seg2_izz_kg_m2" (segment names from the description).
  const std::vector<std::string>& parameter_names() const;
  // θ̂'s columns: "<segment>_m_hat_kg", "<segment>_mcx_hat_kg_m", …, "<segment>_izz_hat_kg_m2".
  const std::vector<EstimateColumn>& estimate_columns() const;
  static const char* estimate_doc() { return "[m, m·c, I about the frame] of every segment"; }
  // Σ of the segments' masses in θ (every 10th entry from the first).
  static std::optional<double> total_mass(const VecX& theta);

  // Y(q, q̇, v, a): joints × parameters, N·m per unit of each parameter, in this regressor's
  // workspace (valid until its next call): nothing allocated per step. Throws
  // std::invalid_argument when an argument has another size than joints().
  const MatX& operator()(const VecX& q, const VecX& dq, const VecX& v, const VecX& a) const;

  struct Impl;

 private:
  friend class UrdfArm;
  explicit ChainRegressor(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace fdcmac
