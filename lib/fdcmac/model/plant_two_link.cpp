// PlantT<Arm>: the two-link plant's one instantiation (model/plant_impl.hpp). Compiled alone,
// outside unity batches (lib/CMakeLists.txt): the RK4 step inlines Arm::state_derivative.
#include "fdcmac/model/plant_impl.hpp"

namespace fdcmac {

template class PlantT<Arm>;

}  // namespace fdcmac
