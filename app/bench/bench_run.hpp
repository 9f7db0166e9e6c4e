// `fdcmac-bench run [CONFIG...]`: wall time of whole experiments and ns per control step, with
// a breakdown of one control step into plant (RK4), controller and recording.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "fdcmac/experiment/experiment_config.hpp"

namespace fdcmac::bench {

struct RunBenchOptions {
  std::vector<std::string> configs;  // default: configs/thesis/method3.yaml and ct_real_k0.5.yaml
  int repeats = 5;
  bool machine = false;
  bool arms = false;                   // also the n-joint cases (bench_arms.hpp)
  std::string robots = "configs/robots";
};

// Median wall time, s, of `repeats` whole runs of `config` (run_experiment, no file output), and
// the control steps of a run.
struct RunWall {
  double seconds = 0.0;
  std::int64_t control_steps = 0;
};
RunWall median_run_wall(const ExperimentConfig& config, int repeats);
// The config at `path`, or nothing after printing the error (the caller exits 2).
std::optional<ExperimentConfig> load_bench_config(const std::string& path);

void add_run_bench(CLI::App& app, RunBenchOptions& options);
int run_run_bench(const RunBenchOptions& options);

}  // namespace fdcmac::bench
