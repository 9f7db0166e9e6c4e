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
    : theta_(arm_parameters(model)),
      gamma_(adaptation_gains(adaptation, arm_parameter_count(model.has_gravity()))),
      projection_(theta_, param_floor) {}

void ParameterEstimate::descend(double tc, const ArmParameters& gradient) {
  theta_ -= tc * gamma_.cwiseProduct(gradient);
  non_finite_ = non_finite_ || !theta_.allFinite();
  projected_ = projection_.project(theta_);
  if (projected_) ++projections_lap_;
}

int ParameterEstimate::write(double* out) const {
  for (Eigen::Index k = 0; k < theta_.size(); ++k) out[k] = theta_(k);
  return static_cast<int>(theta_.size());
}

std::vector<std::string> ParameterEstimate::lap_column_names() const {
  std::vector<std::string> n = names();
  n.emplace_back("param_projections");
  return n;
}

void ParameterEstimate::lap_values(double* out) {
  const int k = write(out);
  out[k] = static_cast<double>(projections_lap_);
  projections_lap_ = 0;
}

}  // namespace fdcmac
