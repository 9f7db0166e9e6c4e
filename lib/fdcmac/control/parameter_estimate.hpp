// The adapted parameter vector θ̂ of the adaptive baselines (slotine_li, adaptive_ct) on every
// arm model type (model/arm_model.hpp): θ̂(0) from the controller's model, the projected Euler
// step of a gradient law with diagonal gain Γ at the control period Tc,
//
//   θ̂ ← Proj(θ̂ − Tc Γ g)        (g: the law's gradient, e.g. Yᵀ s for Slotine–Li)
//
// with Γ, the projection and Tc given by ParameterAdaptationT, which both laws' gains extend,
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
#include <utility>
#include <vector>

#include "fdcmac/control/controller.hpp"
#include "fdcmac/control/parameter_projection.hpp"
#include "fdcmac/io/column_sink.hpp"
#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/arm_dynamics.hpp"
#include "fdcmac/model/arm_model.hpp"
#include "fdcmac/model/arm_regressor.hpp"
#include "fdcmac/model/arm_regressor_chain.hpp"

namespace fdcmac {

// Γ, the projection and Tc of the update, by model type: the two-link arm's Γ for p1 … p5 and its
// box; a chain's Γ per parameter and no projection. The adaptive laws' gains derive from it.
template <class Model>
struct ParameterAdaptationT;

template <>
struct ParameterAdaptationT<Arm> {
  std::array<double, 5> adaptation{};  // Γ diagonal (p1..p5; p4, p5 only with gravity)
  double param_floor = 0.2;            // projection box [f θ0, θ0/f]
  double control_period = 1e-3;        // s: Tc, the Euler step of θ̂

  ArmParameters gains(const ClosedFormRegressor& y) const;
  ParameterProjection projection(const ArmParameters& theta0) const { return ParameterProjection(theta0, param_floor); }
};

template <>
struct ParameterAdaptationT<ArmDynamics> {
  VecX adaptation;               // Γ diagonal, one per regressor parameter (≥ 0; 0 freezes it)
  double control_period = 1e-3;  // s: Tc, the Euler step of θ̂

  const VecX& gains(const ChainRegressor& /*y*/) const { return adaptation; }
  NoProjection projection(const VecX& /*theta0*/) const { return {}; }
};

template <class Model>
class ParameterEstimateT {
 public:
  using Regressor = typename ArmTraits<Model>::Regressor;
  using Projection = typename ArmTraits<Model>::Projection;
  using Theta = typename Regressor::Theta;

  // θ̂(0) = theta0 (one entry per parameter of `regressor`, finite), Γ, the projection around
  // θ̂(0) and Tc from `adaptation`. Throws std::invalid_argument for a wrong size, a non-finite
  // θ̂(0), a negative or non-finite Γ entry, a bad projection floor or Tc ≤ 0.
  ParameterEstimateT(const Regressor& regressor, Theta theta0, const ParameterAdaptationT<Model>& adaptation);

  const Theta& value() const { return theta_; }
  const Projection& projection() const { return projection_; }

  // One projected Euler step θ̂ ← Proj(θ̂ − Tc Γ gradient).
  void descend(const Theta& gradient);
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
  double tc_;
  bool projected_ = false;
  bool non_finite_ = false;
  std::uint64_t projections_lap_ = 0;
};

extern template class ParameterEstimateT<Arm>;
extern template class ParameterEstimateT<ArmDynamics>;

using ParameterEstimate = ParameterEstimateT<Arm>;

// What both adaptive baselines are made of: the regressor Y, the law's gains (over
// ParameterAdaptationT) and the estimate θ̂ with its lap columns; a law (which inherits these
// constructors, its own members initialised where they are declared) adds its torque, its trace
// columns and its fault; its Params' check(joints) throws for the gains the law refuses.
template <class Model, class P>
class AdaptiveLawT : public ControllerT<Model> {
 public:
  using Vec = ArmVec<Model>;
  using Regressor = typename ArmTraits<Model>::Regressor;
  using Theta = typename Regressor::Theta;
  using Params = P;  // the law's gains

  // θ̂(0) = θ of `model`, read from its regressor (built once: for a chain, its recursion).
  AdaptiveLawT(const Model& model, const Params& params)
      : regressor_(model), params_(params), estimate_(regressor_, Theta(regressor_.parameters_of_arm()), params) {
    params.check(regressor_.joints());
  }
  // θ̂(0) = theta0, one entry per parameter of `regressor`. Both throw std::invalid_argument for
  // what ParameterEstimateT and params.check refuse.
  AdaptiveLawT(Regressor regressor, Theta theta0, const Params& params)
      : regressor_(std::move(regressor)), params_(params), estimate_(regressor_, std::move(theta0), params) {
    params.check(regressor_.joints());
  }

  void lap_columns(ColumnSink& out) const override { estimate_.lap_columns(out); }  // θ̂ at lap end, projections
  void start_lap() override { estimate_.start_lap(); }

  const Theta& estimate() const { return estimate_.value(); }
  const typename ArmTraits<Model>::Projection& projection() const { return estimate_.projection(); }
  const Regressor& regressor() const { return regressor_; }

 protected:
  Regressor regressor_;
  Params params_;
  ParameterEstimateT<Model> estimate_;
};

// Γ of the chain baselines (slotine_li, adaptive_ct on a description), one per parameter of `y`:
// link_adaptation(0) for every segment's mass, (1) for its first moments m·c, (2) for its inertias.
VecX chain_gains(const ChainRegressor& y, const Eigen::Vector3d& link_adaptation);

}  // namespace fdcmac
