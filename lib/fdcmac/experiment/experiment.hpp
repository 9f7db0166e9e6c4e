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
  bool trace_recorded = true;  // false: no lap was traced (simulation.trace is its header alone)
};

// The run on the arm the config names: the closed-form two-link arm (Arm), or the arm from
// arm.description (ArmDynamics). With record_trace false (`fdcmac run --no-trace`) the recorder
// traces no lap, whatever output.trace_iterations says: it collects and reserves no trace row,
// and every other output is the same.
ExperimentResult run_experiment(const ExperimentConfig& config, bool record_trace = true);
// The run on arm model type Model, one body for both (experiment.cpp): the plant with its
// options, the reference (the two-link arm: task.path and task.path_schedule; a described arm:
// joint_task, or task.path placed by task.placement), controller.type's law on that model,
// simulate, and the tracking-failure bound from the arm's reach.
template <class Model>
ExperimentResult run_experiment(const ExperimentConfig& config, bool record_trace);
// The simulator's options from the config's sim: and output: sections (both pipelines).
SimulationOptions simulation_options(const ExperimentConfig& config);

// The configured path and the scheduled ones (task.path, task.path_schedule), built on the real
// plant's arm, and the schedule that simulate() takes (pointing into `owned`).
struct ConfiguredPaths {
  std::vector<std::unique_ptr<Path>> owned;
  std::vector<ScheduledPath> schedule;
};
ConfiguredPaths make_paths(const ExperimentConfig& config);

// The files a resolved config names besides itself, by the names of their copies in the run
// directory, with their bytes: the robot descriptions (kArmDescriptionCopy, kModelDescriptionCopy)
// and the path files (task.file: kPathFileCopy; a schedule entry's: path_file_copy_name(K)).
struct ReferencedFile {
  std::string copy;   // the name in the run directory (what config.yaml names)
  std::string bytes;
};
std::vector<ReferencedFile> referenced_files(const ExperimentConfig& config);
// Writes those copies into `run_dir` (which must exist), from the bytes read with the config.
void write_referenced_files(const ExperimentConfig& config, const std::string& run_dir);

// The config hash: FNV-1a 64 of the resolved config text and of the bytes of every file it
// references (config_content_hash), as 16 hex digits; an edited description or path file is a
// different config (--resume reruns it). A config that references no file hashes as its text.
std::string config_hash(const ExperimentConfig& config);

// Writes the files into `run_dir` (created if needed): the referenced files' copies, config.yaml, iterations.csv, trace.csv,
// provenance.json (of `invocation`), summary.json last. A result without a trace (trace_recorded
// false) writes no trace.csv and removes one left by an earlier run; its provenance.json says so.
// Throws std::runtime_error on I/O failure.
void write_run(const std::string& run_dir, const ExperimentConfig& config, const ExperimentResult& result,
               const Invocation& invocation = {});

}  // namespace fdcmac
