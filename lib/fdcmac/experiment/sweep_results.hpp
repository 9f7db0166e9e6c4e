// The files of a sweep directory <out>/<name>/ besides its run directories (docs/sweeps.md):
//
//   sweep-plan.yaml            every run in sweep order: id, config hash, swept values. Written
//                              (identically) by every process running part of the sweep;
//                              `fdcmac merge` reads it to know which runs make the sweep.
//   sweep.csv                  one row per run, in sweep order: the swept values (one column per
//                              key path), status (ok | diverged | failed), the final-iteration metrics
//                              (the last row of the run's iterations.csv, copied verbatim; the
//                              union of the runs' columns, in order of first appearance, empty
//                              where a run lacks one) and run_dir (relative to the sweep
//                              directory, i.e. the run id).
//   sweep-shard-K-of-N.csv     the same, for the runs of shard K of N only.
//
// A row is built from the run directory alone (check_run: summary.json for status, iterations.csv
// for the metrics), never from memory, so a sweep run in one process and one merged from shards give
// byte-identical sweep.csv files.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "fdcmac/experiment/sweep.hpp"

namespace fdcmac {

struct SweepPlan {
  struct Run {
    std::string id;
    std::string config_hash;
    std::vector<std::string> values;  // canonical text, one per key
  };
  std::string name;
  std::string source;
  std::vector<std::string> overrides;
  std::vector<std::string> keys;
  std::vector<Run> runs;
};

inline constexpr const char* kSweepPlanFile = "sweep-plan.yaml";
inline constexpr const char* kSweepCsvFile = "sweep.csv";
std::string shard_csv_file(std::size_t k, std::size_t n);  // "sweep-shard-K-of-N.csv"

SweepPlan make_plan(const Sweep& sweep, const std::vector<std::string>& overrides);
std::string plan_yaml(const SweepPlan& plan);
// Reads <sweep_dir>/sweep-plan.yaml; throws ConfigError naming the file when it is missing or
// malformed.
SweepPlan read_plan(const std::string& sweep_dir);

struct SweepTable {
  std::string csv;
  std::vector<std::size_t> missing;  // run indices without a complete run (check_run)
  std::vector<std::string> problems; // per missing run: why it is not complete (empty: no summary)
  std::vector<std::size_t> stale;    // run indices whose summary is of another config
  std::size_t ok = 0, diverged = 0, failed = 0;
};

// Builds the table of the runs `indices` (in that order) of `plan` from the run directories
// under `sweep_dir`. Missing and stale runs get a row with that status and empty metrics.
// A run counts only when complete (experiment/run_directory.hpp: files that parse and agree with
// its summary); a corrupt one is missing, with its problem.
SweepTable build_sweep_table(const std::string& sweep_dir, const SweepPlan& plan, const std::vector<std::size_t>& indices);

}  // namespace fdcmac
