#include "fdcmac/experiment/sweep_results.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <stdexcept>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "fdcmac/io/config_error.hpp"
#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/experiment/run_directory.hpp"
#include "fdcmac/io/csv.hpp"
#include "fdcmac/io/yaml_reader.hpp"

namespace fdcmac {
namespace {

namespace fs = std::filesystem;

struct RunRow {
  std::string status;
  std::vector<std::pair<std::string, std::string>> metrics;  // column, cell text
};

std::string scalar_or(const YAML::Node& node, const std::string& fallback) {
  return node.IsScalar() ? node.Scalar() : fallback;
}

}  // namespace

std::string shard_csv_file(std::size_t k, std::size_t n) { return fmt::format("sweep-shard-{}-of-{}.csv", k, n); }

SweepPlan make_plan(const Sweep& sweep, const std::vector<std::string>& overrides) {
  SweepPlan plan;
  plan.name = sweep.name;
  plan.source = sweep.source;
  plan.overrides = overrides;
  plan.keys = sweep.keys;
  for (const auto& run : sweep.runs) plan.runs.push_back({run.id, config_hash(run.config), run.values});
  return plan;
}

std::string plan_yaml(const SweepPlan& plan) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  out << YAML::Key << "format" << YAML::Value << 1;
  out << YAML::Key << "name" << YAML::Value << plan.name;
  out << YAML::Key << "source" << YAML::Value << plan.source;
  out << YAML::Key << "overrides" << YAML::Value << YAML::Flow << plan.overrides;
  out << YAML::Key << "keys" << YAML::Value << YAML::Flow << plan.keys;
  out << YAML::Key << "runs" << YAML::Value << YAML::BeginSeq;
  for (const auto& run : plan.runs) {
    out << YAML::Flow << YAML::BeginMap;
    out << YAML::Key << "id" << YAML::Value << YAML::DoubleQuoted << run.id;
    out << YAML::Key << "config_hash" << YAML::Value << YAML::DoubleQuoted << run.config_hash;
    out << YAML::Key << "values" << YAML::Value << YAML::Flow << YAML::BeginSeq;
    for (const auto& v : run.values) out << YAML::DoubleQuoted << v;
    out << YAML::EndSeq << YAML::EndMap;
  }
  out << YAML::EndSeq << YAML::EndMap;
  return std::string("# fdcmac sweep plan (docs/sweeps.md): the runs of this sweep in order, written by `fdcmac run`\n"
                     "# and read by `fdcmac merge` to rebuild sweep.csv from the run directories.\n") +
         out.c_str() + "\n";
}

SweepPlan read_plan(const std::string& sweep_dir) {
  const fs::path path = fs::path(sweep_dir) / kSweepPlanFile;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw ConfigError(fmt::format("{}: no {} here; expected a sweep directory <out>/<name> written by `fdcmac run`",
                                  sweep_dir, kSweepPlanFile));
  }
  try {
    // The strict reader: read errors named, anchors, aliases and a second document refused.
    const YamlDocument doc = YamlDocument::from_file(path.string());
    const YAML::Node root = doc.root();
    if (!root.IsMap() || scalar_or(root["format"], "") != "1" || !root["keys"].IsSequence() || !root["runs"].IsSequence()) {
      throw ConfigError(fmt::format("{}: not an fdcmac sweep plan of format 1", path.string()));
    }
    SweepPlan plan;
    plan.name = scalar_or(root["name"], "");
    plan.source = scalar_or(root["source"], "");
    for (const auto& o : root["overrides"]) plan.overrides.push_back(o.as<std::string>());
    for (const auto& k : root["keys"]) plan.keys.push_back(k.as<std::string>());
    for (const auto& r : root["runs"]) {
      SweepPlan::Run run;
      run.id = scalar_or(r["id"], "");
      run.config_hash = scalar_or(r["config_hash"], "");
      for (const auto& v : r["values"]) run.values.push_back(v.as<std::string>());
      if (run.id.empty() || run.id.find('/') != std::string::npos || run.id == "." || run.id == ".." ||
          run.config_hash.empty() || run.values.size() != plan.keys.size()) {
        throw ConfigError(fmt::format("{}: run {} is malformed", path.string(), plan.runs.size()));
      }
      plan.runs.push_back(std::move(run));
    }
    return plan;
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}: not a readable sweep plan: {}", path.string(), e.what()));
  }
}

SweepTable build_sweep_table(const std::string& sweep_dir, const SweepPlan& plan, const std::vector<std::size_t>& indices) {
  SweepTable table;
  std::vector<std::string> columns;
  std::vector<RunRow> rows;
  std::vector<std::string> statuses;
  for (std::size_t i : indices) {
    const SweepPlan::Run& run = plan.runs.at(i);
    const fs::path dir = fs::path(sweep_dir) / run.id;
    RunRow row;
    const RunCheck check = check_run(dir.string(), run.config_hash);
    switch (check.state) {
      case RunState::complete:
        // The final-iteration metrics: the last row of iterations.csv, cells copied as written.
        row.status = check.status;
        for (std::size_t c = 0; c < check.final_row.size(); ++c) row.metrics.emplace_back(check.columns[c], check.final_row[c]);
        if (row.status == "ok") ++table.ok;
        if (row.status == "diverged") ++table.diverged;
        if (row.status == "failed") ++table.failed;
        break;
      case RunState::missing:
        row.status = "missing";
        table.missing.push_back(i);
        table.problems.push_back(check.problem);
        break;
      case RunState::stale:
        row.status = "stale";
        table.stale.push_back(i);
        break;
    }
    for (const auto& m : row.metrics) {
      if (std::find(columns.begin(), columns.end(), m.first) == columns.end()) columns.push_back(m.first);
    }
    rows.push_back(std::move(row));
  }

  std::string& csv = table.csv;
  for (const auto& k : plan.keys) csv += csv_cell(k) + ",";
  csv += "status";
  for (const auto& c : columns) csv += "," + csv_cell(c);
  csv += ",run_dir\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const SweepPlan::Run& run = plan.runs[indices[r]];
    for (const auto& v : run.values) csv += csv_cell(v) + ",";
    csv += csv_cell(rows[r].status);
    std::map<std::string, std::string> cells(rows[r].metrics.begin(), rows[r].metrics.end());
    for (const auto& c : columns) {
      const auto it = cells.find(c);
      csv += "," + (it == cells.end() ? std::string() : csv_cell(it->second));
    }
    csv += "," + csv_cell(run.id) + "\n";
  }
  return table;
}

}  // namespace fdcmac
