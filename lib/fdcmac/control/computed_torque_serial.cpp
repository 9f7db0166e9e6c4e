// ComputedTorqueT on any serial chain behind ArmDynamics (computed_torque.hpp).
#include "fdcmac/control/computed_torque_impl.hpp"

namespace fdcmac {
template class ComputedTorqueT<ArmDynamics>;
}  // namespace fdcmac
