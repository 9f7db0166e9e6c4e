// One experiment from its resolved config to its files in the run directory <out>/<name>/
// (experiment/run_directory.hpp: config.yaml, iterations.csv, trace.csv, summary.json). Each file
// is written atomically, summary.json last. A diverged run is a result (status "diverged"), not
// an error.
#pragma once

#include <cstdint>
#include <string>

#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/sim/simulator.hpp"

namespace fdcmac {

struct ExperimentResult {
  SimulationResult simulation;
  double wall_time_s = 0.0;
};

ExperimentResult run_experiment(const ExperimentConfig& config);
// The simulator's options from the config's sim: and output: sections (both pipelines).
SimulationOptions simulation_options(const ExperimentConfig& config);

// FNV-1a 64-bit hash of the resolved config text, as 16 hex digits (config_text_hash(to_yaml)).
std::string config_hash(const ExperimentConfig& config);

// Writes the four files into `run_dir` (created if needed). Throws std::runtime_error on I/O failure.
void write_run(const std::string& run_dir, const ExperimentConfig& config, const ExperimentResult& result);

std::string summary_json(const ExperimentConfig& config, const ExperimentResult& result);

}  // namespace fdcmac
