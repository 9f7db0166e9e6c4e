// PdT on the two-link closed form (pd_controller.hpp).
#include "fdcmac/control/pd_controller_impl.hpp"

namespace fdcmac {
template class PdT<Arm>;
}  // namespace fdcmac
