// The summary of a sweep over its replicates (issue 14, docs/outputs.md "sweep-summary.csv"):
// the runs of sweep.csv grouped by the values of the `by` keys — by default every swept key but
// `replicate` and `seed`, i.e. each group is the runs that differ only in seed — and per group:
//   <key columns>  the group's values, in the sweep's key order
//   runs, ok, diverged, failed
//   per final-lap metric M of sweep.csv (every numeric column after `status`, but iteration and
//   samples): mean_M, std_M, min_M, max_M, ci95_lo_M, ci95_hi_M over the group's ok runs
//   (experiment/sample_statistics.hpp: sample std, Student t interval of the mean); a diverged
//   run's last lap is not a final lap of the same kind, and a failed run did not follow its path
//   (experiment/tracking_failure.hpp), so both are counted, not averaged. A cell
//   is empty where the value is undefined (std and CI of one run) or no ok run has the metric.
// Groups are in the order of their first run in sweep.csv. M keeps its unit suffix at the end.
#pragma once

#include <string>
#include <vector>

#include "fdcmac/experiment/sweep_results.hpp"

namespace fdcmac {

inline constexpr const char* kSweepSummaryFile = "sweep-summary.csv";

// True when the sweep has replicates (it sweeps `replicate`): run and merge then write
// sweep-summary.csv next to sweep.csv.
bool has_replicates(const SweepPlan& plan);

// The keys a summary groups by: `by` (each a swept key path, or its label in the run ids), or,
// when empty, every swept key but `replicate` and `seed`. Throws ConfigError naming a `by` key
// that is not swept, and the swept keys.
std::vector<std::string> summary_keys(const SweepPlan& plan, const std::vector<std::string>& by);

// The summary CSV of `sweep_csv` (the text of the plan's sweep.csv), grouped by `keys`, of the
// final-lap metrics `metrics` in that order (empty: every metric, in sweep.csv's order).
// Throws std::runtime_error when sweep.csv lacks a key or status column, and ConfigError naming
// a name of `metrics` that is not a metric column of sweep.csv, with the metrics it has.
std::string summarize_sweep(const std::string& sweep_csv, const std::vector<std::string>& keys,
                            const std::vector<std::string>& metrics = {});


// Checks `sweep_csv` (the text of file `file`) against the sweep's plan before it is summarized,
// throwing ConfigError "FILE: row R (line L), column C: ..." (R the 1-based data row) on:
// malformed CSV; a header without the plan's keys, status or run_dir; a row count other than the
// plan's or a row whose run_dir or key values are not the plan's run at that place (a row missing,
// added or moved); an unknown status; and in an ok row, a metric cell that is not a finite number
// (empty is allowed: a run without that column). Diverged and failed runs are counted, not
// averaged: their cells must be empty or numbers (a diverged run's inf and nan included).
void check_sweep_csv(const std::string& sweep_csv, const SweepPlan& plan, const std::string& file);

// After sweep.csv (text `sweep_csv`) is written into `sweep_dir`: when the sweep has replicates,
// writes <sweep_dir>/sweep-summary.csv (default keys), atomically. Returns whether it did.
bool write_sweep_summary(const std::string& sweep_dir, const SweepPlan& plan, const std::string& sweep_csv);

}  // namespace fdcmac
