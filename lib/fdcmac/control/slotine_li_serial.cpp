// SlotineLiT on any serial chain behind ArmDynamics (slotine_li.hpp).
#include "fdcmac/control/slotine_li_impl.hpp"

namespace fdcmac {
template class SlotineLiT<ArmDynamics>;
}  // namespace fdcmac
