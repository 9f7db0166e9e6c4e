// ComputedTorqueT on the two-link closed form (computed_torque.hpp).
#include "fdcmac/control/computed_torque_impl.hpp"

namespace fdcmac {
template class ComputedTorqueT<Arm>;
}  // namespace fdcmac
