// IlcControllerT<ArmDynamics> (control/ilc.hpp), instantiated once.
#include "fdcmac/control/ilc_impl.hpp"

namespace fdcmac {
template class IlcControllerT<ArmDynamics>;
}  // namespace fdcmac
