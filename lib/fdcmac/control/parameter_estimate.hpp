// The adapted parameter vector θ̂ = [p1, p2, p3 (, p4, p5)] of the adaptive baselines
// (slotine_li, adaptive_ct): θ̂(0) from the controller's model, the projected Euler step of a
// gradient law with diagonal gain Γ,
//
//   θ̂ ← Proj(θ̂ − Tc Γ g)        (g: the law's gradient, e.g. Yᵀ s for Slotine–Li)
//
// and what a run records of it: θ̂ in the trace and at the end of every lap, with the number of
// projected steps in the lap.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/arm_regressor.hpp"
#include "fdcmac/control/parameter_projection.hpp"
#include "fdcmac/io/column_sink.hpp"

namespace fdcmac {

class ParameterEstimate {
 public:
  // Γ = diag(adaptation[0..n)), n = 3, or 5 when the model has gravity. Throws
  // std::invalid_argument for a negative or non-finite Γ entry or a bad projection floor.
  ParameterEstimate(const Arm& model, const std::array<double, 5>& adaptation, double param_floor);

  const ArmParameters& value() const { return theta_; }
  const ParameterProjection& projection() const { return projection_; }
  bool has_gravity() const { return theta_.size() == kArmParametersMax; }

  // One projected Euler step θ̂ ← Proj(θ̂ − tc Γ gradient).
  void descend(double tc, const ArmParameters& gradient);
  bool projected() const { return projected_; }  // by the last descend()
  void clear_projected() { projected_ = false; }
  bool non_finite() const { return non_finite_; }  // ever, checked before the projection could hide it

  // θ̂ in the trace (after the step's update).
  void trace_columns(ColumnSink& out) const;
  // `param_projected`: whether the last descend() was projected (a controller places it among its own trace columns).
  void projected_column(ColumnSink& out) const;
  // iterations.csv: θ̂ at the lap's end and `param_projections`, the lap's projected steps.
  void lap_columns(ColumnSink& out) const;
  void start_lap() { projections_lap_ = 0; }

 private:
  std::vector<std::string> names_;  // p1_hat_kg_m2 …, one per entry of θ̂
  ArmParameters theta_;
  ArmParameters gamma_;
  ParameterProjection projection_;
  bool projected_ = false;
  bool non_finite_ = false;
  std::uint64_t projections_lap_ = 0;
};

}  // namespace fdcmac
