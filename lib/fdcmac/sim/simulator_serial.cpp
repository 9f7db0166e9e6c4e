// simulate_laps<ArmDynamics>: the serial chain's closed loop (sim/simulator_impl.hpp).
#include "fdcmac/sim/simulator_impl.hpp"

namespace fdcmac {

template SimulationResult simulate_laps<ArmDynamics>(PlantT<ArmDynamics>&, const std::vector<ScheduledLap<ArmDynamics>>&, ControllerT<ArmDynamics>&,
                                                     const SimulationOptions&, std::int64_t);

}  // namespace fdcmac
