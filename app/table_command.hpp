// `fdcmac table TREE [--changed] [--keys KEY,...] [--metrics M,...] [--format csv|markdown]
//               [--out FILE]`
//
// A results tree as one table (issue 23), what was configured beside what came out, printed as
// CSV or a Markdown table (`|` in a cell escaped as `\|`) on standard output, or FILE (atomically).
// One row per run directory under TREE: a directory holding summary.json
// (experiment/run_directory); the walk does not descend into one, and rows are in the byte order
// of their paths relative to TREE ("." for TREE itself). Columns:
//   run      the relative path
//   status   summary.json's status (ok, diverged)
//   <key>    config keys of the run's resolved config.yaml, as dotted paths (controller.gain,
//            task.center): those of --keys, and with --changed every key that has two values or
//            more among the runs that have it (but `name`, which every run of a sweep has its own
//            of, and the run column already tells; a key only some runs have, with one value,
//            belongs to a section that another key, such as controller.type, chooses); a value is
//            its YAML text, a list in flow form ([0, 1.2]); empty where a run lacks the key;
//   <metric> final-lap metrics of summary.json's final_iteration, --metrics (default
//            rms_pos_err_m, max_pos_err_m): the number's shortest round-trip text, empty for null
//            or where a run lacks it.
// Keys come in config.yaml order (of the first run that has them), then the metrics as asked.
// Exit status: 0 written; 1 FILE could not be written; 2 bad command line, TREE not a directory
// or without runs, a key or metric that no run has (named, with the ones that exist), or a run's
// summary.json or config.yaml that cannot be read or parsed (named) — nothing written.
#pragma once

#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace fdcmac::cli {

struct TableOptions {
  std::string tree;
  bool changed = false;
  std::vector<std::string> keys;
  std::vector<std::string> metrics;  // empty: the default pair
  std::string format = "csv";
  std::string out;
};

void add_table_command(CLI::App& app, TableOptions& options);
int table_command(const TableOptions& options);

}  // namespace fdcmac::cli
