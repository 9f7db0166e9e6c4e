#include "merge_command.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <numeric>

#include <fmt/format.h>

#include "exit_codes.hpp"
#include "standard_output.hpp"
#include "fdcmac/io/atomic_file.hpp"
#include "fdcmac/io/config_error.hpp"
#include "fdcmac/experiment/run_warnings.hpp"
#include "fdcmac/experiment/sweep_results.hpp"
#include "fdcmac/experiment/sweep_summary.hpp"

namespace fdcmac::cli {
namespace {

namespace fs = std::filesystem;

// "a, b, c and 4 more" — the first few ids of a long list.
std::string some_ids(const SweepPlan& plan, const std::vector<std::size_t>& indices) {
  constexpr std::size_t kShown = 5;
  std::vector<std::string> ids;
  for (std::size_t i = 0; i < std::min(kShown, indices.size()); ++i) ids.push_back(plan.runs[indices[i]].id);
  std::string text = fmt::format("{}", fmt::join(ids, " "));
  if (indices.size() > kShown) text += fmt::format(" and {} more", indices.size() - kShown);
  return text;
}

}  // namespace

void add_merge_command(CLI::App& app, MergeOptions& options) {
  CLI::App* merge = app.add_subcommand("merge", "Rebuild sweep.csv of sweep directories from their run directories (after shards)");
  merge->add_option("dirs", options.dirs, "Sweep directories <out>/<name> (each holds sweep-plan.yaml)")
      ->required()
      ->check(CLI::ExistingDirectory);
  merge->add_flag("--allow-missing", options.allow_missing,
                  "Write sweep.csv even when runs are missing or stale, with status 'missing' or 'stale' in their rows");
  merge->add_flag("-q,--quiet", options.quiet, "Print nothing but errors");
}

int merge_command(const MergeOptions& options) {
  std::vector<SweepPlan> plans;
  try {
    for (const auto& dir : options.dirs) plans.push_back(read_plan(dir));
  } catch (const ConfigError& e) {
    print_err("fdcmac: error: {}\n", e.what());
    return kExitBadInput;
  }
  int status = kExitOk;
  for (std::size_t d = 0; d < options.dirs.size(); ++d) {
    const std::string& dir = options.dirs[d];
    const SweepPlan& plan = plans[d];
    try {
      std::vector<std::size_t> all(plan.runs.size());
      std::iota(all.begin(), all.end(), std::size_t{0});
      const SweepTable table = build_sweep_table(dir, plan, all);
      const bool incomplete = !table.missing.empty() || !table.stale.empty();
      if (!table.missing.empty()) {
        print_err("fdcmac: {}: {} of {} runs have no completed summary: {}\n", dir, table.missing.size(),
                   plan.runs.size(), some_ids(plan, table.missing));
        // Runs with a summary whose files do not make a complete run: say why (the first few).
        std::size_t shown = 0;
        for (const auto& problem : table.problems) {
          if (!problem.empty() && shown++ < 5) print_err("fdcmac:   not complete: {}\n", problem);
        }
      }
      if (!table.stale.empty()) {
        print_err("fdcmac: {}: {} of {} runs hold a summary of a different config (the config changed since?): {}\n",
                   dir, table.stale.size(), plan.runs.size(), some_ids(plan, table.stale));
      }
      if (incomplete && !options.allow_missing) {
        status = kExitFailure;
        print_err("fdcmac: {}: sweep.csv not written; run the missing runs (e.g. `fdcmac run {} --resume`) "
                   "or pass --allow-missing\n", dir, plan.source.empty() ? "CONFIG" : plan.source);
        continue;
      }
      const fs::path csv = fs::path(dir) / kSweepCsvFile;
      write_file_atomically(csv.string(), table.csv);
      write_sweep_summary(dir, plan, table.csv);
      if (!options.quiet) {
        print_out("{}: {} runs: {} ok, {} diverged, {} failed, {} missing, {} stale -> {}\n", plan.name, plan.runs.size(),
                   table.ok, table.diverged, table.failed, table.missing.size(), table.stale.size(), csv.string());
        for (const std::string& warning : sweep_warnings(plan.name, table.csv)) print_err("{}\n", warning);
      }
    } catch (const std::exception& e) {
      print_err("fdcmac: error: {}: {}\n", dir, e.what());
      status = kExitFailure;
    }
  }
  return status;
}

}  // namespace fdcmac::cli
