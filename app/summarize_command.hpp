// `fdcmac summarize SWEEP_DIR [--by KEY,...] [--metrics M,...] [--out FILE]`
//
// The per-group statistics of a sweep's final-lap metrics over its replicates
// (experiment/sweep_summary.hpp; docs/outputs.md "sweep-summary.csv"), read from
// <SWEEP_DIR>/sweep-plan.yaml and sweep.csv, printed as CSV (or written to FILE, atomically).
// --by groups by the given swept keys (key paths or their run-id labels) instead of every swept
// key but replicate and seed; --metrics keeps only those metrics' columns, in the order given.
// Exit status: 0 written; 1 FILE could not be written;
// 2 bad command line, a directory that is not a complete sweep, a --by key that is not swept or a
// --metrics name that is not a metric of sweep.csv —
// nothing written.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace fdcmac::cli {

struct SummarizeOptions {
  std::string dir;
  std::vector<std::string> by;
  std::vector<std::string> metrics;  // empty: every metric
  std::string out;
};

void add_summarize_command(CLI::App& app, SummarizeOptions& options);
int summarize_command(const SummarizeOptions& options);

}  // namespace fdcmac::cli
