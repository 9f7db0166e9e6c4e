// ParameterEstimateT on any serial chain behind ArmDynamics (parameter_estimate.hpp).
#include "fdcmac/control/parameter_estimate_impl.hpp"

namespace fdcmac {
template class ParameterEstimateT<ArmDynamics>;
}  // namespace fdcmac
