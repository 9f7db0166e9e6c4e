// `fdcmac-bench cmac`: ns per control step of the two thesis networks (C_M: 10 inputs → 3
// outputs, C_F: 10 inputs → 2 outputs; SPEC §5) for each operation — activate, evaluate,
// update — and for the full step, over layers Q × table sizes, median of repeated runs.
#pragma once

#include <cstddef>
#include <vector>

namespace CLI {
class App;
}

namespace fdcmac::bench {

struct CmacBenchOptions {
  std::vector<int> layers{8, 16, 32};
  std::vector<std::size_t> tables{std::size_t{1} << 12, std::size_t{1} << 16, std::size_t{1} << 20};
  int cells = 8;        // cells per layer on every input
  int steps = 12000;    // control steps per run: one 12 s lap at 1 ms
  int repeats = 15;     // runs per case; the median is reported
  bool machine = false;  // one `case=… layers=… table=… ns=…` line per figure
  // Independent uniform inputs instead of the smooth trajectory: no step-to-step locality, the
  // worst case for the caches and for the activation's row memo.
  bool random_inputs = false;
};

// Registers the `cmac` subcommand and its options (validated) on `app`.
CLI::App* add_cmac_bench(CLI::App& app, CmacBenchOptions& options);

// Runs the benchmark, prints the table (or machine lines) to stdout; returns the exit code.
int run_cmac_bench(const CmacBenchOptions& options);

}  // namespace fdcmac::bench
