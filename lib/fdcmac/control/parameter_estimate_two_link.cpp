// ParameterEstimateT on the two-link closed form (parameter_estimate.hpp), and the two-link
// baselines' Γ.
#include "fdcmac/control/parameter_estimate_impl.hpp"

namespace fdcmac {

template class ParameterEstimateT<Arm>;

ArmParameters two_link_gains(const std::array<double, 5>& adaptation, bool gravity) {
  const int count = arm_parameter_count(gravity);
  ArmParameters g(count);
  for (int i = 0; i < count; ++i) g(i) = adaptation[static_cast<std::size_t>(i)];
  return g;
}

}  // namespace fdcmac
