// `fdcmac-bench run [CONFIG...]`: whole experiments on either arm kind (the closed-form two-link
// arm, or an arm from arm.description), wall time and ns per control step, with a breakdown of
// one control step into plant (RK4), controller and the rest (simulator loop, reference,
// recorder). Instructions per step (the figure that does not depend on the machine's load): run
// it under callgrind counting only inside the simulation,
//   valgrind --tool=callgrind --toggle-collect='fdcmac::simulate*'
//     build/app/fdcmac-bench run --laps 1 -r 1 --whole-only CONFIG
// and divide the program total (callgrind_annotate's first line) by the printed control steps
// (docs/performance.md).
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace fdcmac::bench {

struct RunBenchOptions {
  // default: configs/thesis/method3.yaml, ct_real_k0.5.yaml and the three UR5 examples
  std::vector<std::string> configs;
  int repeats = 5;
  int laps = 0;             // > 0: run this many laps instead of the config's iterations
  bool whole_only = false;  // only the whole run (no plant and controller split)
  bool machine = false;
  bool arms = false;        // also the n-joint cases (bench_arms.hpp)
  std::string robots = "configs/robots";
};

void add_run_bench(CLI::App& app, RunBenchOptions& options);
int run_run_bench(const RunBenchOptions& options);

}  // namespace fdcmac::bench
