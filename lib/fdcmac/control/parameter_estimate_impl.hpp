// ParameterEstimateT's definitions (parameter_estimate.hpp), included only by the instantiation
// units parameter_estimate_two_link.cpp and parameter_estimate_serial.cpp.
#pragma once

#include <cmath>
#include <optional>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "fdcmac/control/parameter_estimate.hpp"

namespace fdcmac {

template <class Model>
ParameterEstimateT<Model>::ParameterEstimateT(const Regressor& regressor, Theta theta0, const ParameterAdaptationT<Model>& adaptation)
    : columns_(regressor.estimate_columns()),
      trace_doc_(fmt::format("the estimate θ̂ = {} after the step's update", regressor.estimate_doc())),
      lap_doc_("the estimate θ̂ at the lap's end"),
      theta_(std::move(theta0)),
      gamma_(adaptation.gains(regressor)),
      projection_(adaptation.projection(theta_)),
      tc_(adaptation.control_period) {
  if (!std::isfinite(tc_) || !(tc_ > 0.0)) throw std::invalid_argument("parameter estimate: control_period must be > 0");
  const Eigen::Index p = regressor.parameters();
  if (theta_.size() != p || !theta_.allFinite()) {
    throw std::invalid_argument(fmt::format("parameter estimate: θ̂(0) needs {} finite entries, got {}", p, theta_.size()));
  }
  if (gamma_.size() != p) throw std::invalid_argument(fmt::format("adaptation gains Γ need {} entries, got {}", p, gamma_.size()));
  for (Eigen::Index i = 0; i < p; ++i) {
    if (!std::isfinite(gamma_(i)) || gamma_(i) < 0.0) throw std::invalid_argument("adaptation gains Γ must be finite and >= 0");
  }
}

template <class Model>
void ParameterEstimateT<Model>::descend(const Theta& gradient) {
  theta_ -= tc_ * gamma_.cwiseProduct(gradient);
  non_finite_ = non_finite_ || !theta_.allFinite();
  projected_ = projection_.project(theta_);
  if (projected_) ++projections_lap_;
}

template <class Model>
void ParameterEstimateT<Model>::trace_columns(ColumnSink& out) const {
  for (Eigen::Index k = 0; k < theta_.size(); ++k) {
    const EstimateColumn& c = columns_[static_cast<std::size_t>(k)];
    out.put(c.name, c.unit, trace_doc_, theta_(k));
  }
}

template <class Model>
void ParameterEstimateT<Model>::lap_columns(ColumnSink& out) const {
  for (Eigen::Index k = 0; k < theta_.size(); ++k) {
    const EstimateColumn& c = columns_[static_cast<std::size_t>(k)];
    out.put(c.name, c.unit, lap_doc_, theta_(k));
  }
  if constexpr (Projection::kProjects) {
    out.put("param_projections", "count", "control steps of the lap whose update the projection changed",
            static_cast<double>(projections_lap_));
  }
  if (const std::optional<double> mass = Regressor::total_mass(theta_)) {
    out.put("mass_hat_total_kg", "kg", "Σ of the segments' estimated masses m̂ at lap end (the payload shows here)", *mass);
  }
}

template <class Model>
void ParameterEstimateT<Model>::projected_column(ColumnSink& out) const {
  if constexpr (Projection::kProjects) out.put("param_projected", "—", "1 if this step's update of θ̂ was projected", projected_ ? 1.0 : 0.0);
}

}  // namespace fdcmac
