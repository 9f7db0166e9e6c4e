// simulate_laps<Arm>: the two-link closed loop's one instantiation (sim/simulator_impl.hpp).
// Compiled alone, outside unity batches (lib/CMakeLists.txt), so its inlining is its own.
#include "fdcmac/sim/simulator_impl.hpp"

namespace fdcmac {

template SimulationResult simulate_laps<Arm>(Plant&, const std::vector<ScheduledLap<Arm>>&, Controller&, const SimulationOptions&,
                                             std::int64_t);

}  // namespace fdcmac
