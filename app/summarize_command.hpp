// `fdcmac summarize SWEEP_DIR [--by KEY,...] [--out FILE]`
//
// The per-group statistics of a sweep's final-lap metrics over its replicates
// (experiment/sweep_summary.hpp; docs/outputs.md "sweep-summary.csv"), read from
// <SWEEP_DIR>/sweep-plan.yaml and sweep.csv, printed as CSV (or written to FILE, atomically).
// --by groups by the given swept keys (key paths or their run-id labels) instead of every swept
// key but replicate and seed. Exit status: 0 written; 1 FILE could not be written;
// 2 bad command line, a directory that is not a complete sweep, or a --by key that is not swept —
// nothing written.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace fdcmac::cli {

struct SummarizeOptions {
  std::string dir;
  std::vector<std::string> by;
  std::string out;
};

void add_summarize_command(CLI::App& app, SummarizeOptions& options);
int summarize_command(const SummarizeOptions& options);

}  // namespace fdcmac::cli
