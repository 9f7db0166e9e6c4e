#include "table_command.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include <fmt/format.h>

#include "exit_codes.hpp"
#include "standard_output.hpp"
#include "fdcmac/experiment/run_directory.hpp"
#include "fdcmac/io/config_error.hpp"
#include "fdcmac/io/csv.hpp"
#include "fdcmac/io/file_reader.hpp"
#include "fdcmac/io/json.hpp"
#include "fdcmac/io/yaml_reader.hpp"

namespace fdcmac::cli {
namespace table_detail {

struct RunTableOptions {
  bool changed = false;               // add every config key whose value differs across the runs
  std::vector<std::string> keys;      // config keys always shown (dotted paths)
  std::vector<std::string> metrics = {"rms_pos_err_m", "max_pos_err_m"};
};

struct RunTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
};

namespace fs = std::filesystem;

// A YAML value as flow text: a scalar as written (unquoted), [a, b], {k: v}.
std::string flow_text(const YAML::Node& node) {
  if (node.IsScalar()) return node.Scalar();
  if (node.IsNull() || !node.IsDefined()) return "";
  std::vector<std::string> items;
  if (node.IsSequence()) {
    for (const auto& item : node) items.push_back(flow_text(item));
    return fmt::format("[{}]", fmt::join(items, ", "));
  }
  for (const auto& kv : node) items.push_back(kv.first.Scalar() + ": " + flow_text(kv.second));
  return fmt::format("{{{}}}", fmt::join(items, ", "));
}

// Every leaf of a config's maps as (dotted path, flow text), in file order; lists are leaves.
void flatten(const YAML::Node& node, const std::string& prefix, std::vector<std::pair<std::string, std::string>>& out) {
  if (!node.IsMap()) {
    out.emplace_back(prefix, flow_text(node));
    return;
  }
  for (const auto& kv : node) flatten(kv.second, prefix.empty() ? kv.first.Scalar() : prefix + "." + kv.first.Scalar(), out);
}

std::string number_text(const Json& v) {
  if (v.is_null()) return "";
  if (v.is_number_unsigned()) return fmt::format("{}", v.get<std::uint64_t>());
  if (v.is_number_integer()) return fmt::format("{}", v.get<std::int64_t>());
  if (v.is_number()) return fmt::format("{}", v.get<double>());
  if (v.is_string()) return v.get<std::string>();
  return v.dump();
}

struct RunEntry {
  std::string path;  // relative to the tree
  std::string status;
  std::map<std::string, std::string> config;
  std::vector<std::string> config_order;
  std::map<std::string, std::string> metrics;
  std::vector<std::string> metric_order;
};

void find_runs(const fs::path& dir, std::vector<fs::path>& out) {
  if (fs::is_regular_file(dir / kSummaryFile)) {
    out.push_back(dir);
    return;  // a run directory holds no runs
  }
  std::vector<fs::path> children;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.is_directory()) children.push_back(e.path());
  }
  std::sort(children.begin(), children.end());
  for (const auto& c : children) find_runs(c, out);
}

RunEntry read_run(const fs::path& tree, const fs::path& dir) {
  RunEntry r;
  r.path = fs::relative(dir, tree).generic_string();
  const std::string summary_path = (dir / kSummaryFile).string();
  const Json summary = parse_json(read_file(summary_path), summary_path);
  if (!summary.is_object()) throw ConfigError(fmt::format("{}: not a JSON object", summary_path));
  r.status = summary.contains("status") && summary["status"].is_string() ? summary["status"].get<std::string>() : "";
  if (summary.contains("final_iteration") && summary["final_iteration"].is_object()) {
    for (const auto& [name, value] : summary["final_iteration"].items()) {
      r.metrics[name] = number_text(value);
      r.metric_order.push_back(name);
    }
  }
  const fs::path config = dir / kConfigFile;
  if (fs::exists(config)) {
    std::vector<std::pair<std::string, std::string>> leaves;
    flatten(YamlDocument::from_file(config.string()).root(), "", leaves);
    for (auto& [key, value] : leaves) {
      r.config_order.push_back(key);
      r.config[key] = std::move(value);
    }
  }
  return r;
}

// The first-seen order of names over the runs.
std::vector<std::string> union_in_order(const std::vector<RunEntry>& runs, std::vector<std::string> RunEntry::*order) {
  std::vector<std::string> out;
  std::set<std::string> seen;
  for (const auto& r : runs) {
    for (const auto& name : r.*order) {
      if (seen.insert(name).second) out.push_back(name);
    }
  }
  return out;
}



RunTable run_table(const std::string& tree, const RunTableOptions& options) {
  if (!fs::is_directory(tree)) throw ConfigError(fmt::format("{}: not a directory", tree));
  std::vector<fs::path> dirs;
  find_runs(fs::path(tree), dirs);
  if (dirs.empty()) throw ConfigError(fmt::format("{}: no run directory (one holding {}) under it", tree, kSummaryFile));
  std::vector<RunEntry> runs;
  for (const auto& d : dirs) runs.push_back(read_run(fs::path(tree), d));

  const std::vector<std::string> all_keys = union_in_order(runs, &RunEntry::config_order);
  const std::vector<std::string> all_metrics = union_in_order(runs, &RunEntry::metric_order);
  for (const auto& k : options.keys) {
    if (std::find(all_keys.begin(), all_keys.end(), k) == all_keys.end()) {
      throw ConfigError(fmt::format("--keys {}: no run under {} has this config key (keys: {})", k, tree, fmt::join(all_keys, ", ")));
    }
  }
  for (const auto& m : options.metrics) {
    if (std::find(all_metrics.begin(), all_metrics.end(), m) == all_metrics.end()) {
      throw ConfigError(fmt::format("--metrics {}: no run under {} has this final metric (metrics: {})", m, tree,
                                    all_metrics.empty() ? std::string("none") : fmt::format("{}", fmt::join(all_metrics, ", "))));
    }
  }
  std::vector<std::string> keys;
  for (const auto& k : all_keys) {
    bool shown = std::find(options.keys.begin(), options.keys.end(), k) != options.keys.end();
    if (!shown && options.changed && k != "name") {
      // Two values among the runs that have the key. A key that only some runs have, all with one
      // value, belongs to a section another key chooses (controller.method of forward_cmac runs
      // beside computed-torque runs): controller.type already shows that difference.
      std::set<std::string> values;
      for (const auto& r : runs) {
        if (const auto it = r.config.find(k); it != r.config.end()) values.insert(it->second);
      }
      shown = values.size() > 1;
    }
    if (shown) keys.push_back(k);
  }

  RunTable t;
  t.header = {"run", "status"};
  t.header.insert(t.header.end(), keys.begin(), keys.end());
  t.header.insert(t.header.end(), options.metrics.begin(), options.metrics.end());
  for (const auto& r : runs) {
    std::vector<std::string> row{r.path, r.status};
    for (const auto& k : keys) row.push_back(r.config.count(k) ? r.config.at(k) : "");
    for (const auto& m : options.metrics) row.push_back(r.metrics.count(m) ? r.metrics.at(m) : "");
    t.rows.push_back(std::move(row));
  }
  return t;
}

std::string run_table_csv(const RunTable& table) {
  std::string out;
  const auto line = [&out](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) out += (i ? "," : "") + csv_cell(cells[i]);
    out += '\n';
  };
  line(table.header);
  for (const auto& row : table.rows) line(row);
  return out;
}

std::string run_table_markdown(const RunTable& table) {
  std::string out;
  const auto line = [&out](const std::vector<std::string>& cells) {
    out += "|";
    for (const auto& c : cells) {
      std::string escaped;
      for (const char ch : c) escaped += ch == '|' ? std::string("\\|") : std::string(1, ch);
      out += " " + escaped + " |";
    }
    out += '\n';
  };
  line(table.header);
  out += "|";
  for (std::size_t i = 0; i < table.header.size(); ++i) out += " --- |";
  out += '\n';
  for (const auto& row : table.rows) line(row);
  return out;
}

}  // namespace table_detail

void add_table_command(CLI::App& app, TableOptions& options) {
  CLI::App* cmd = app.add_subcommand("table", "One row per run of a results tree: what changed between runs, and chosen final metrics");
  cmd->add_option("tree", options.tree, "A results tree (an --out directory, a sweep directory, a run directory)")->required();
  cmd->add_flag("--changed", options.changed, "Add a column for every config key whose value differs between the runs");
  cmd->add_option("--keys", options.keys, "Config keys to show (dotted paths, e.g. controller.gain), comma-separated")
      ->delimiter(',')
      ->type_name("KEY,...");
  cmd->add_option("--metrics", options.metrics,
                  "Final-lap metrics of summary.json to show, comma-separated (default rms_pos_err_m,max_pos_err_m)")
      ->delimiter(',')
      ->type_name("METRIC,...");
  cmd->add_option("--format", options.format, "Output format")->check(CLI::IsMember({"csv", "markdown"}))->capture_default_str();
  cmd->add_option("-o,--out", options.out, "Write the table to FILE instead of standard output")->type_name("FILE");
}

int table_command(const TableOptions& options) {
  std::string text;
  try {
    using namespace table_detail;
    RunTableOptions table;
    table.changed = options.changed;
    table.keys = options.keys;
    if (!options.metrics.empty()) table.metrics = options.metrics;
    const RunTable t = run_table(options.tree, table);
    text = options.format == "markdown" ? run_table_markdown(t) : run_table_csv(t);
  } catch (const std::exception& e) {
    print_err("fdcmac: error: {}\n", e.what());
    return kExitBadInput;
  }
  return print_or_write(options.out, text);
}

}  // namespace fdcmac::cli
