// One experiment from its resolved config to its files:
//   <out>/<name>/config.yaml      the resolved config (re-runnable as is)
//   <out>/<name>/iterations.csv   one row per lap (SPEC §8)
//   <out>/<name>/trace.csv        decimated time trace of the traced laps
//   <out>/<name>/summary.json     version, config hash, status, final-lap metrics, wall time
// Each file is written atomically, summary.json last, so a run directory with a summary is
// complete. A diverged run is a result (status "diverged"), not an error.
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

// FNV-1a 64-bit hash of the resolved config text, as 16 hex digits.
std::string config_hash(const ExperimentConfig& config);

// Writes the four files into `run_dir` (created if needed). Throws std::runtime_error on I/O failure.
void write_run(const std::string& run_dir, const ExperimentConfig& config, const ExperimentResult& result);

std::string summary_json(const ExperimentConfig& config, const ExperimentResult& result);

}  // namespace fdcmac
