// PlantT<ArmDynamics>: the serial chain's plant (model/plant_impl.hpp).
#include "fdcmac/model/plant_impl.hpp"

namespace fdcmac {

template class PlantT<ArmDynamics>;

}  // namespace fdcmac
