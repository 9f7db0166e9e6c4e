// SlotineLiT on the two-link closed form (slotine_li.hpp).
#include "fdcmac/control/slotine_li_impl.hpp"

namespace fdcmac {
template class SlotineLiT<Arm>;
}  // namespace fdcmac
