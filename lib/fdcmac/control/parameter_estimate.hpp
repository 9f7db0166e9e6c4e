// The adapted parameter vector θ̂ of the adaptive baselines (slotine_li, adaptive_ct) on every
// arm model type (model/arm_model.hpp): θ̂(0) from the controller's model, the projected Euler
// step of a gradient law with diagonal gain Γ,
//
//   θ̂ ← Proj(θ̂ − Tc Γ g)        (g: the law's gradient, e.g. Yᵀ s for Slotine–Li)
//
// and what a run records of it: θ̂ in the trace and at the end of every lap, one column per
// parameter named by the model's regressor (ArmTraits::Regressor: p1_hat_kg_m2 … on the
// two-link arm, <segment>_m_hat_kg … on a chain), with, where the model has a projection
// (ArmTraits::Projection: the two-link box; a chain has none), whether the step was projected
// and the number of projected steps in the lap.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "fdcmac/control/parameter_projection.hpp"
#include "fdcmac/io/column_sink.hpp"
#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/arm_dynamics.hpp"
#include "fdcmac/model/arm_model.hpp"
#include "fdcmac/model/arm_regressor.hpp"
#include "fdcmac/model/arm_regressor_chain.hpp"

namespace fdcmac {

template <class Model>
class ParameterEstimateT {
 public:
  using Regressor = typename ArmTraits<Model>::Regressor;
  using Projection = typename ArmTraits<Model>::Projection;
  using Theta = typename Regressor::Theta;

  // θ̂(0) = theta0 (one entry per parameter of `regressor`, finite), Γ = diag(gamma). Throws
  // std::invalid_argument for a wrong size, a non-finite θ̂(0) or a negative or non-finite Γ entry.
  ParameterEstimateT(const Regressor& regressor, Theta theta0, Theta gamma, Projection projection);

  const Theta& value() const { return theta_; }
  const Projection& projection() const { return projection_; }

  // One projected Euler step θ̂ ← Proj(θ̂ − tc Γ gradient).
  void descend(double tc, const Theta& gradient);
  bool projected() const { return projected_; }  // by the last descend()
  void clear_projected() { projected_ = false; }
  bool non_finite() const { return non_finite_; }  // ever, checked before the projection could hide it

  // θ̂ in the trace (after the step's update).
  void trace_columns(ColumnSink& out) const;
  // `param_projected`: whether the last descend() was projected (a controller places it among its
  // own trace columns); nothing where the model has no projection.
  void projected_column(ColumnSink& out) const;
  // iterations.csv: θ̂ at the lap's end and, with a projection, `param_projections`, the lap's
  // projected steps; where the parameters hold masses (a chain's), `mass_hat_total_kg`, their sum.
  void lap_columns(ColumnSink& out) const;
  void start_lap() { projections_lap_ = 0; }

 private:
  std::vector<EstimateColumn> columns_;  // one per entry of θ̂
  std::string trace_doc_, lap_doc_;
  Theta theta_;
  Theta gamma_;
  Projection projection_;
  bool projected_ = false;
  bool non_finite_ = false;
  std::uint64_t projections_lap_ = 0;
};

extern template class ParameterEstimateT<Arm>;
extern template class ParameterEstimateT<ArmDynamics>;

using ParameterEstimate = ParameterEstimateT<Arm>;

// Γ of the two-link baselines: the first 3 (5 with gravity) entries of `adaptation`, for p1 … p5.
ArmParameters two_link_gains(const std::array<double, 5>& adaptation, bool gravity);

// Γ of the chain baselines (slotine_li, adaptive_ct on a description), one per parameter of `y`:
// link_adaptation(0) for every segment's mass, (1) for its first moments m·c, (2) for its inertias.
VecX chain_gains(const ChainRegressor& y, const Eigen::Vector3d& link_adaptation);

}  // namespace fdcmac
