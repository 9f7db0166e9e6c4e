// `fdcmac merge DIR... [--allow-missing] [--quiet]`
//
// Rebuilds <DIR>/sweep.csv of each sweep directory DIR (<out>/<name>, holding sweep-plan.yaml)
// from its run directories, e.g. after the shards of a sweep ran on several machines
// (docs/cluster.md). The result equals the sweep.csv of the same sweep run in one process, byte
// for byte. Exit status: 0 every sweep.csv written; 1 a run is missing or stale (its summary is
// of another config: the config changed since) and no --allow-missing, so that sweep.csv is not
// written, or a file could not be read or written; 2 bad command line or a DIR that is not a
// sweep directory. --allow-missing writes sweep.csv anyway, those rows with status missing or
// stale and empty metrics, and exits 0.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace fdcmac::cli {

struct MergeOptions {
  std::vector<std::string> dirs;
  bool allow_missing = false;
  bool quiet = false;
};

void add_merge_command(CLI::App& app, MergeOptions& options);
int merge_command(const MergeOptions& options);

}  // namespace fdcmac::cli
