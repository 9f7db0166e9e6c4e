// IlcControllerT<Arm> (control/ilc.hpp), instantiated once.
#include "fdcmac/control/ilc_impl.hpp"

namespace fdcmac {
template class IlcControllerT<Arm>;
}  // namespace fdcmac
