// `fdcmac-bench sweep`: throughput of a whole sweep through the batch runner (docs/sweeps.md) —
// runs per second and simulated control steps per second at each thread count, files written
// as `fdcmac run` writes them (into a temporary directory, removed afterwards), and the speedup
// over the first thread count. Default: configs/thesis/ch6_payload.yaml at -j 1 and -j 2.
#pragma once

#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace fdcmac::bench {

struct SweepBenchOptions {
  std::string config = "configs/thesis/ch6_payload.yaml";
  std::vector<unsigned> jobs{1, 2};
  std::vector<std::string> overrides;  // --set, as for `fdcmac run`
  int repeats = 1;                     // sweeps per thread count; the median time is reported
  bool machine = false;                // one `case=sweep jobs=… runs_per_s=…` line per thread count
};

CLI::App* add_sweep_bench(CLI::App& app, SweepBenchOptions& options);
int run_sweep_bench(const SweepBenchOptions& options);

}  // namespace fdcmac::bench
