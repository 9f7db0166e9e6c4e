// `fdcmac run CONFIG... [--out DIR] [--set key.path=value ...] [-j N] [--resume] [--shard K/N]
//              [--no-trace] [--progress | --quiet]`
//
// Each CONFIG is one experiment, or a sweep when it has a `sweep:` block (docs/sweeps.md); `-`
// is standard input, and pipes or <(...) work (each read once). The plan (experiment/job_plan)
// validates every config and every sweep run before anything runs (exit 2, nothing written). The
// runs of all configs then go, in command-line order, to a pool of N worker threads (default:
// the cores this process may use); a sweep writes <out>/<name>/<id>/ per run, then <out>/<name>/sweep.csv
// (and, with replicates, sweep-summary.csv) and provenance.json (provenance-shard-K-of-N.json for a shard).
// --no-trace: no run records or writes trace.csv (a stale one is removed); every other file is the
// same, and each run's provenance.json says it has no trace (experiment/run_directory.hpp).
// Exit status: 0 all done; 1 a run could not be written (other runs stop starting); 2 bad
// input; 128 + the signal number (130 for Ctrl-C, 143 for SIGTERM) when interrupted.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace fdcmac::cli {


struct RunOptions {
  std::vector<std::string> configs;
  std::string out = "out";
  std::vector<std::string> overrides;
  bool quiet = false;
  bool progress = false;
  unsigned jobs = 1;  // set to the number of cores by add_run_command
  bool resume = false;
  bool no_trace = false;
  std::string shard;  // "K/N", empty for all runs
  std::vector<std::string> command_line;  // argv, for provenance.json (set by main)
  std::string started_utc;                // the process's start, for provenance.json (set by main)
};

void add_run_command(CLI::App& app, RunOptions& options);
int run_command(const RunOptions& options);

}  // namespace fdcmac::cli
