// ParameterEstimateT on the two-link closed form (parameter_estimate.hpp), and the two-link
// baselines' Γ.
#include "fdcmac/control/parameter_estimate_impl.hpp"

namespace fdcmac {

template class ParameterEstimateT<Arm>;

// The first 3 (5 with gravity) entries of `adaptation`, for p1 … p5.
ArmParameters ParameterAdaptationT<Arm>::gains(const ClosedFormRegressor& y) const {
  const int count = y.parameters();
  ArmParameters g(count);
  for (int i = 0; i < count; ++i) g(i) = adaptation[static_cast<std::size_t>(i)];
  return g;
}

}  // namespace fdcmac
