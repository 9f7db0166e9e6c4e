#include "fdcmac/control/parameter_estimate.hpp"

#include <cmath>
#include <stdexcept>

namespace fdcmac {
namespace {

ArmParameters adaptation_gains(const std::array<double, 5>& gamma, int count) {
  ArmParameters g(count);
  for (int i = 0; i < count; ++i) {
    const double v = gamma[static_cast<std::size_t>(i)];
    if (!std::isfinite(v) || v < 0.0) throw std::invalid_argument("adaptation gains Γ must be finite and >= 0");
    g(i) = v;
  }
  return g;
}

}  // namespace

ParameterEstimate::ParameterEstimate(const Arm& model, const std::array<double, 5>& adaptation, double param_floor)
    : names_(arm_parameter_estimate_names(arm_parameter_count(model.has_gravity()))),
      theta_(arm_parameters(model)),
      gamma_(adaptation_gains(adaptation, arm_parameter_count(model.has_gravity()))),
      projection_(theta_, param_floor) {}

void ParameterEstimate::descend(double tc, const ArmParameters& gradient) {
  theta_ -= tc * gamma_.cwiseProduct(gradient);
  non_finite_ = non_finite_ || !theta_.allFinite();
  projected_ = projection_.project(theta_);
  if (projected_) ++projections_lap_;
}

void ParameterEstimate::trace_columns(ColumnSink& out) const {
  for (Eigen::Index k = 0; k < theta_.size(); ++k) {
    out.put(names_[static_cast<std::size_t>(k)], k < 3 ? "kg·m²" : "N·m",
            "the estimate θ̂ = [p1, p2, p3 (, p4, p5)] after the step's update", theta_(k));
  }
}

void ParameterEstimate::lap_columns(ColumnSink& out) const {
  for (Eigen::Index k = 0; k < theta_.size(); ++k) {
    out.put(names_[static_cast<std::size_t>(k)], k < 3 ? "kg·m²" : "N·m", "the estimate θ̂ at the lap's end", theta_(k));
  }
  out.put("param_projections", "count", "control steps of the lap whose update the projection changed",
          static_cast<double>(projections_lap_));
}

void ParameterEstimate::projected_column(ColumnSink& out) const {
  out.put("param_projected", "—", "1 if this step's update of θ̂ was projected", projected_ ? 1.0 : 0.0);
}

}  // namespace fdcmac
