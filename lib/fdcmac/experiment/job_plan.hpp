// The runs of one `fdcmac run` command: its configs (each a single experiment or a sweep) read
// and validated, then flattened into batch jobs in command-line order and cut to one shard
// (docs/sweeps.md, docs/cluster.md).
//
// plan_jobs() reads each config file exactly once and validates every config and every sweep
// run before returning; it writes nothing, so bad input (a ConfigError) leaves every output
// directory as it was. Cost: linear in the number of runs, in time and memory (each run's
// resolved config is held once, by its job; runs of other shards are hashed for the plan file
// and dropped).
//
// A sweep directory's sweep.csv vouches that every run directory of the plan is complete, so:
// - prepare_sweep_dirs(), just before the runs start, writes sweep-plan.yaml only when its
//   content changes, and then removes sweep.csv, which vouched for the old plan (and
//   sweep-summary.csv, made from it);
// - discard_sweep_csv() removes it (or this shard's CSV) just before the first run of the sweep
//   rewrites its directory (BatchOptions::before_write).
// So over a complete sweep directory a command that fails validation, or a --resume that finds
// every run complete, leaves sweep-plan.yaml and sweep.csv as they were.
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fdcmac/experiment/batch.hpp"
#include "fdcmac/experiment/sweep.hpp"
#include "fdcmac/experiment/sweep_results.hpp"

namespace fdcmac {

// One config of the command line.
struct PlannedConfig {
  std::string path;
  std::string name;       // the experiment's or the sweep's name
  std::string dir;        // the run directory, or the sweep directory
  bool is_sweep = false;
  std::size_t run_count = 1;  // runs of the config, all shards
  SweepPlan plan;             // sweeps only: every run's id, hash and values
  std::size_t first_job = 0;  // its jobs in JobPlan::jobs (this shard's only)
  std::size_t job_count = 0;
};

struct JobPlan {
  std::vector<PlannedConfig> configs;
  std::vector<BatchJob> jobs;            // this shard's runs, in command-line order
  std::vector<std::size_t> owner;        // job -> config
  std::vector<std::size_t> sweep_index;  // job -> run index within its sweep (0 for a single run)
};

// Called while a sweep is expanded: runs validated so far of `total` (a progress display).
using PlanProgress = std::function<void(const std::string& path, std::size_t done, std::size_t total)>;

// Reads, validates and names every config of `paths` (with the --set `overrides`), and lists
// the jobs of `shard` (all jobs when empty) with their directories under `out`. Throws
// ConfigError for any bad config, and when two configs share a name.
JobPlan plan_jobs(const std::vector<std::string>& paths, const std::vector<std::string>& overrides,
                  const std::string& out, const std::optional<Shard>& shard, const PlanProgress& progress = nullptr);

// Creates each sweep directory and writes its plan (see the header comment). Throws
// std::runtime_error naming the directory or file.
void prepare_sweep_dirs(const JobPlan& plan, const std::optional<Shard>& shard);
void discard_sweep_csv(const PlannedConfig& config, const std::optional<Shard>& shard);
// The sweep CSV file of this command: sweep.csv, or sweep-shard-K-of-N.csv.
std::string sweep_csv_name(const std::optional<Shard>& shard);
// provenance.json, or provenance-shard-K-of-N.json for a shard: the sweep directory's provenance.
std::string sweep_provenance_name(const std::optional<Shard>& shard);

}  // namespace fdcmac
