// `fdcmac-bench run --arms`: ns per control step of the n-joint pipeline (issue 15) for
// n = 2 (the closed form behind ArmDynamics, and configs/robots/two_link.urdf through KDL), 3
// (three_link_planar.urdf) and 6 (ur5.urdf, gravity), each split into plant (one RK4 step) and
// controller (ComputedTorqueT<ArmDynamics> and ForwardCmacT<ArmDynamics> method 3, the exact model) and the rest (recorder).
#pragma once

#include <string>

namespace fdcmac::bench {

// `robots`: the directory of the shipped robots (configs/robots). Returns the exit code.
int run_arms_bench(const std::string& robots, int repeats, bool machine);

}  // namespace fdcmac::bench
