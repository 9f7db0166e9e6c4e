// TrainedCells (lib/fdcmac/control/trained_cells.hpp).
#include "fdcmac/control/trained_cells.hpp"

namespace fdcmac {

void TrainedCells::start_lap() {
  for (std::uint8_t& s : state_) {
    if (s == kThisLap) s = kEarlier;
  }
  hits_ = visits_ = 0;
}

}  // namespace fdcmac
