// PdT on any serial chain behind ArmDynamics (pd_controller.hpp).
#include "fdcmac/control/pd_controller_impl.hpp"

namespace fdcmac {
template class PdT<ArmDynamics>;
}  // namespace fdcmac
