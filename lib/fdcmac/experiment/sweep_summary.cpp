#include "fdcmac/experiment/sweep_summary.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/experiment/sample_statistics.hpp"
#include "fdcmac/io/atomic_file.hpp"
#include "fdcmac/io/config_error.hpp"
#include "fdcmac/io/csv.hpp"

namespace fdcmac {
namespace {

bool is_seed_key(const std::string& key) { return key == "replicate" || key == "seed"; }

std::string cell(double v) { return std::isfinite(v) ? fmt::format("{}", v) : std::string(); }

std::size_t column_of(const CsvRows& csv, const std::string& name) {
  const std::size_t c = csv.column(name);
  if (c == csv.header.size()) throw std::runtime_error(fmt::format("sweep.csv has no column '{}'", name));
  return c;
}

// The 1-based line on which each record of `text` starts (a quoted cell may hold a line break).
std::vector<std::size_t> record_lines(const std::string& text) {
  std::vector<std::size_t> starts{1};
  std::size_t line = 1;
  bool quoted = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (ch == '"') quoted = !quoted;
    if (ch != '\n') continue;
    ++line;
    if (!quoted && i + 1 < text.size()) starts.push_back(line);
  }
  return starts;
}

// The statuses a sweep.csv row may carry: ok, diverged and failed (a completed run,
// experiment/tracking_failure.hpp), missing and stale (written by `fdcmac merge --allow-missing`:
// counted in `runs`, none of the others).
bool is_sweep_status(const std::string& status) {
  return status == "ok" || status == "diverged" || status == "failed" || status == "missing" || status == "stale";
}

}  // namespace

void check_sweep_csv(const std::string& sweep_csv, const SweepPlan& plan, const std::string& file) {
  CsvRows csv;
  try {
    csv = parse_csv_rows(sweep_csv);
  } catch (const std::exception& e) {
    throw ConfigError(fmt::format("{}: {}", file, e.what()));
  }
  auto find = [&](const std::string& name) {
    const std::size_t c = csv.column(name);
    if (c == csv.header.size()) throw ConfigError(fmt::format("{}: line 1: no column '{}'", file, name));
    return c;
  };
  std::vector<std::size_t> key_cols;
  for (const auto& k : plan.keys) key_cols.push_back(find(k));
  const std::size_t status_col = find("status");
  const std::size_t dir_col = find("run_dir");
  const std::vector<std::size_t> lines = record_lines(sweep_csv);
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    const auto& row = csv.rows[r];
    const std::size_t line = r + 1 < lines.size() ? lines[r + 1] : 0;
    auto fail = [&](std::size_t c, const std::string& why) {
      throw ConfigError(fmt::format("{}: row {} (line {}), column {}: {}", file, r + 1, line, csv.header[c], why));
    };
    if (r >= plan.runs.size()) {
      fail(dir_col, fmt::format("a row beyond the plan's {} runs (sweep-plan.yaml)", plan.runs.size()));
    }
    const SweepPlan::Run& run = plan.runs[r];
    if (row[dir_col] != run.id) fail(dir_col, fmt::format("expected run '{}' of the plan here, got '{}'", run.id, row[dir_col]));
    for (std::size_t k = 0; k < key_cols.size(); ++k) {
      if (row[key_cols[k]] != run.values[k]) {
        fail(key_cols[k], fmt::format("expected the plan's value '{}', got '{}'", run.values[k], row[key_cols[k]]));
      }
    }
    const std::string& status = row[status_col];
    if (!is_sweep_status(status)) fail(status_col, fmt::format("expected ok, diverged, failed, missing or stale, got '{}'", status));
    for (std::size_t c = status_col + 1; c < csv.header.size(); ++c) {
      if (c == dir_col || row[c].empty()) continue;
      double v = 0.0;
      if (!parse_number(row[c], v)) fail(c, fmt::format("expected a number, got '{}'", row[c]));
      if (status == "ok" && !std::isfinite(v)) fail(c, fmt::format("expected a finite number in an ok run, got '{}'", row[c]));
      if (status == "missing" || status == "stale") fail(c, fmt::format("expected no metric in a {} row, got '{}'", status, row[c]));
    }
  }
  if (csv.rows.size() < plan.runs.size()) {
    throw ConfigError(fmt::format("{}: {} rows, but the plan (sweep-plan.yaml) has {} runs: run '{}' has no row", file,
                                  csv.rows.size(), plan.runs.size(), plan.runs[csv.rows.size()].id));
  }
}

bool has_replicates(const SweepPlan& plan) {
  return std::find(plan.keys.begin(), plan.keys.end(), "replicate") != plan.keys.end();
}

std::vector<std::string> summary_keys(const SweepPlan& plan, const std::vector<std::string>& by) {
  std::vector<std::string> keys;
  if (by.empty()) {
    for (const auto& k : plan.keys) {
      if (!is_seed_key(k)) keys.push_back(k);
    }
    return keys;
  }
  const std::vector<std::string> labels = run_id_labels(plan.keys);
  for (const auto& b : by) {
    std::size_t found = plan.keys.size();
    for (std::size_t i = 0; i < plan.keys.size(); ++i) {
      if (plan.keys[i] == b || labels[i] == b) found = i;
    }
    if (found == plan.keys.size()) {
      throw ConfigError(fmt::format("--by {}: not a swept key of sweep '{}' (swept: {})", b, plan.name, fmt::join(plan.keys, ", ")));
    }
    if (std::find(keys.begin(), keys.end(), plan.keys[found]) == keys.end()) keys.push_back(plan.keys[found]);
  }
  // The sweep's key order, whatever the order given.
  std::vector<std::string> ordered;
  for (const auto& k : plan.keys) {
    if (std::find(keys.begin(), keys.end(), k) != keys.end()) ordered.push_back(k);
  }
  return ordered;
}

std::string summarize_sweep(const std::string& sweep_csv, const std::vector<std::string>& keys,
                            const std::vector<std::string>& metrics) {
  const CsvRows csv = parse_csv_rows(sweep_csv);
  std::vector<std::size_t> key_cols;
  for (const auto& k : keys) key_cols.push_back(column_of(csv, k));
  const std::size_t status_col = column_of(csv, "status");
  std::vector<std::size_t> metric_cols;
  for (std::size_t c = status_col + 1; c < csv.header.size(); ++c) {
    const std::string& name = csv.header[c];
    if (name != "run_dir" && name != "iteration" && name != "samples") metric_cols.push_back(c);
  }
  if (!metrics.empty()) {
    std::vector<std::size_t> chosen;
    for (const auto& m : metrics) {
      const auto it = std::find_if(metric_cols.begin(), metric_cols.end(), [&](std::size_t c) { return csv.header[c] == m; });
      if (it == metric_cols.end()) {
        std::vector<std::string> names;
        for (std::size_t c : metric_cols) names.push_back(csv.header[c]);
        throw ConfigError(fmt::format("--metrics {}: not a final-lap metric of sweep.csv (metrics: {})", m, fmt::join(names, ", ")));
      }
      chosen.push_back(*it);
    }
    metric_cols = chosen;
  }

  struct Group {
    std::vector<std::string> values;
    std::size_t runs = 0, ok = 0, diverged = 0, failed = 0;
    std::vector<std::vector<double>> metrics;  // per metric column: the ok runs' values
  };
  std::vector<Group> groups;
  std::map<std::vector<std::string>, std::size_t> index;
  for (const auto& row : csv.rows) {
    std::vector<std::string> values;
    for (std::size_t c : key_cols) values.push_back(row[c]);
    auto [it, fresh] = index.emplace(values, groups.size());
    if (fresh) groups.push_back(Group{values, 0, 0, 0, 0, std::vector<std::vector<double>>(metric_cols.size())});
    Group& g = groups[it->second];
    ++g.runs;
    if (row[status_col] == "diverged") ++g.diverged;
    if (row[status_col] == "failed") ++g.failed;
    if (row[status_col] != "ok") continue;
    ++g.ok;
    for (std::size_t m = 0; m < metric_cols.size(); ++m) {
      double v = 0.0;
      if (parse_number(row[metric_cols[m]], v) && std::isfinite(v)) g.metrics[m].push_back(v);
    }
  }

  std::vector<std::string> header = keys;
  for (const char* c : {"runs", "ok", "diverged", "failed"}) header.emplace_back(c);
  for (std::size_t c : metric_cols) {
    for (const char* stat : {"mean", "std", "min", "max", "ci95_lo", "ci95_hi"}) header.push_back(fmt::format("{}_{}", stat, csv.header[c]));
  }
  std::string out;
  auto line = [&out](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + csv_cell(cells[i]);
    out += '\n';
  };
  line(header);
  for (const Group& g : groups) {
    std::vector<std::string> cells = g.values;
    for (std::size_t n : {g.runs, g.ok, g.diverged, g.failed}) cells.push_back(fmt::format("{}", n));
    for (const auto& values : g.metrics) {
      const SampleStats s = sample_stats(values);
      for (double v : {s.mean, s.std_dev, s.min, s.max, s.ci95_lo, s.ci95_hi}) cells.push_back(cell(v));
    }
    line(cells);
  }
  return out;
}

bool write_sweep_summary(const std::string& sweep_dir, const SweepPlan& plan, const std::string& sweep_csv) {
  if (!has_replicates(plan)) return false;
  const std::string path = (std::filesystem::path(sweep_dir) / kSweepSummaryFile).string();
  write_file_atomically(path, summarize_sweep(sweep_csv, summary_keys(plan, {})));
  return true;
}

}  // namespace fdcmac
