#include "summarize_command.hpp"

#include <cstdio>
#include <filesystem>

#include <fmt/format.h>

#include "exit_codes.hpp"
#include "standard_output.hpp"
#include "fdcmac/experiment/sweep_summary.hpp"
#include "fdcmac/io/atomic_file.hpp"
#include "fdcmac/io/config_error.hpp"
#include "fdcmac/io/file_reader.hpp"

namespace fdcmac::cli {

void add_summarize_command(CLI::App& app, SummarizeOptions& options) {
  CLI::App* cmd = app.add_subcommand(
      "summarize", "Mean, std, min, max and 95 % Student t CI of every final-lap metric per group of a sweep's runs");
  cmd->footer(
      "Groups: the runs of sweep.csv that differ only in replicate and seed (default), or that share the values of\n"
      "the --by keys. Per group: runs, ok, diverged, failed, and mean_M, std_M (sample), min_M, max_M, ci95_lo_M,\n"
      "ci95_hi_M (mean +- t(0.975, n-1) std / sqrt(n)) of each metric M over the ok runs (docs/outputs.md).");
  cmd->add_option("dir", options.dir, "A sweep directory <out>/<name> (sweep-plan.yaml and sweep.csv)")
      ->required()
      ->check(CLI::ExistingDirectory);
  cmd->add_option("--by", options.by, "Group by these swept keys (paths or run-id labels), comma-separated")
      ->delimiter(',')
      ->type_name("KEY,...");
  cmd->add_option("--metrics", options.metrics, "Only these final-lap metrics (sweep.csv column names), comma-separated")
      ->delimiter(',')
      ->type_name("METRIC,...");
  cmd->add_option("-o,--out", options.out, "Write the CSV to FILE instead of standard output")->type_name("FILE");
}

int summarize_command(const SummarizeOptions& options) {
  std::string csv;
  try {
    const std::string sweep_csv = (std::filesystem::path(options.dir) / kSweepCsvFile).string();
    if (!options.out.empty()) {
      // Refused before anything is read or written: an output that is not a regular file, or
      // that is one of this command's inputs (the sweep's own sweep.csv or sweep-plan.yaml).
      check_output_target(options.out);
      for (const std::string& input : {sweep_csv, (std::filesystem::path(options.dir) / kSweepPlanFile).string()}) {
        if (same_file(options.out, input)) {
          throw ConfigError(fmt::format("--out {}: is {}, an input of this command; name another file", options.out, input));
        }
      }
    }
    const SweepPlan plan = read_plan(options.dir);
    const std::vector<std::string> keys = summary_keys(plan, options.by);
    if (!std::filesystem::is_regular_file(sweep_csv)) {
      throw ConfigError(fmt::format("{}: no sweep.csv (an incomplete sweep? run it with --resume, or `fdcmac merge` its "
                                    "shards)", options.dir));
    }
    const std::string text = read_file(sweep_csv, "sweep table");
    check_sweep_csv(text, plan, sweep_csv);
    csv = summarize_sweep(text, keys, options.metrics);
  } catch (const std::exception& e) {
    print_err("fdcmac: error: {}\n", e.what());
    return kExitBadInput;
  }
  return print_or_write(options.out, csv);
}

}  // namespace fdcmac::cli
