// AdaptiveComputedTorqueT on the two-link closed form (adaptive_computed_torque.hpp).
#include "fdcmac/control/adaptive_computed_torque_impl.hpp"

namespace fdcmac {
template class AdaptiveComputedTorqueT<Arm>;
}  // namespace fdcmac
