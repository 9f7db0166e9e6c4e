// `fdcmac-bench chain-run [CONFIG...]`: ns per control step of whole n-joint experiments (issue 24:
// computed torque, method 3 and Slotine–Li on the UR5, configs/examples/ur5_*.yaml by default),
// split into the plant's RK4 step and the controller's compute(); the rest is the simulator
// loop, the reference and the recorder. Instructions per step (the figure that does not depend on
// the machine's load): run it under callgrind counting only inside the simulation,
//   valgrind --tool=callgrind --toggle-collect='fdcmac::simulate*'
//     build/app/fdcmac-bench chain-run --laps 1 -r 1 --whole-only CONFIG
// and divide the program total (callgrind_annotate's first line) by the printed control steps
// (docs/performance.md).
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace fdcmac::bench {

struct ChainRunBenchOptions {
  std::vector<std::string> configs;  // default: the three UR5 examples
  int repeats = 3;
  int laps = 0;             // > 0: run this many laps instead of the config's iterations
  bool whole_only = false;  // only the whole run (no plant and controller split)
  bool machine = false;
};

void add_chain_run_bench(CLI::App& app, ChainRunBenchOptions& options);
int run_chain_run_bench(const ChainRunBenchOptions& options);

}  // namespace fdcmac::bench
