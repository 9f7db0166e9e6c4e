// ParameterEstimateT on the two-link closed form (parameter_estimate.hpp), and the two-link
// baselines' Γ and estimate.
#include "fdcmac/control/parameter_estimate_impl.hpp"

namespace fdcmac {

template class ParameterEstimateT<Arm>;

ArmParameters two_link_gains(const std::array<double, 5>& adaptation, bool gravity) {
  const int count = arm_parameter_count(gravity);
  ArmParameters g(count);
  for (int i = 0; i < count; ++i) g(i) = adaptation[static_cast<std::size_t>(i)];
  return g;
}

ParameterEstimate two_link_estimate(const Arm& model, const std::array<double, 5>& adaptation, double param_floor) {
  const ClosedFormRegressor y(model);
  ArmParameters gamma = two_link_gains(adaptation, model.has_gravity());
  ParameterProjection box(y.parameters_of_arm(), param_floor);
  return ParameterEstimate(y, y.parameters_of_arm(), std::move(gamma), std::move(box));
}

}  // namespace fdcmac
