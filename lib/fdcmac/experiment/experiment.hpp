// One experiment from its resolved config to its files in the run directory <out>/<name>/
// (experiment/run_directory.hpp: config.yaml, iterations.csv, trace.csv, provenance.json,
// summary.json). Each file
// is written atomically, summary.json last. A diverged run is a result (status "diverged"), not
// an error; so is one that completes without following its path (status "failed",
// experiment/tracking_failure.hpp).
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>
#include <string>

#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/experiment/provenance.hpp"
#include "fdcmac/experiment/tracking_failure.hpp"
#include "fdcmac/sim/simulator.hpp"

namespace fdcmac {

struct ExperimentResult {
  SimulationResult simulation;
  std::optional<TrackingFailure> failure;  // completed, but the last lap exceeds sim.fail_error
  double wall_time_s = 0.0;
  std::string started_utc;  // for provenance.json
};

ExperimentResult run_experiment(const ExperimentConfig& config);
// The simulator's options from the config's sim: and output: sections (both pipelines).
SimulationOptions simulation_options(const ExperimentConfig& config);

// The configured path and the scheduled ones (task.path, task.path_schedule), built on the real
// plant's arm, and the schedule that simulate() takes (pointing into `owned`).
struct ConfiguredPaths {
  std::vector<std::unique_ptr<Path>> owned;
  std::vector<ScheduledPath> schedule;
};
ConfiguredPaths make_paths(const ExperimentConfig& config);

// FNV-1a 64-bit hash of the resolved config text, as 16 hex digits (config_text_hash(to_yaml)).
std::string config_hash(const ExperimentConfig& config);

// Writes the files into `run_dir` (created if needed): config.yaml, iterations.csv, trace.csv,
// provenance.json (of `invocation`), summary.json last. Throws std::runtime_error on I/O failure.
void write_run(const std::string& run_dir, const ExperimentConfig& config, const ExperimentResult& result,
               const Invocation& invocation = {});

std::string summary_json(const ExperimentConfig& config, const ExperimentResult& result);

}  // namespace fdcmac
