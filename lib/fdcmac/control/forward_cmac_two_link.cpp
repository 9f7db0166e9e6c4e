// ForwardCmacT on the two-link arm: every control step of the thesis runs, so this unit compiles
// alone (lib/CMakeLists.txt), outside the unity batches.
#include "fdcmac/control/forward_cmac_impl.hpp"

namespace fdcmac {
template class ForwardCmacT<Arm>;
}  // namespace fdcmac
