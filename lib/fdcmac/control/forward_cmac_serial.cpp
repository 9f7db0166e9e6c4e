// ForwardCmacT on a serial chain (ArmDynamics).
#include "fdcmac/control/forward_cmac_impl.hpp"

namespace fdcmac {
template class ForwardCmacT<ArmDynamics>;
}  // namespace fdcmac
