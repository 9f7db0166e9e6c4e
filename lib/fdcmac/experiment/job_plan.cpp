#include "fdcmac/experiment/job_plan.hpp"

#include <filesystem>
#include <set>
#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/io/atomic_file.hpp"
#include "fdcmac/io/config_error.hpp"
#include "fdcmac/io/file_reader.hpp"
#include "fdcmac/experiment/sweep_summary.hpp"

namespace fdcmac {
namespace {

namespace fs = std::filesystem;

// Writes `content` to `path` unless the file already holds exactly that (several shards on a
// shared file system write the same plan). True when the file changed.
bool write_if_changed(const fs::path& path, const std::string& content) {
  std::error_code ec;
  if (fs::is_regular_file(path, ec)) {
    try {
      if (read_file(path.string()) == content) return false;
    } catch (const FileReadError&) {
      // unreadable: write it anew
    }
  }
  write_file_atomically(path.string(), content);
  return true;
}

// The single experiment or sweep of one config file, read once. Throws ConfigError.
struct LoadedConfig {
  std::optional<Sweep> sweep;
  ExperimentConfig config;  // when not a sweep
};
LoadedConfig load_config(const std::string& path, const std::vector<std::string>& overrides, const PlanProgress& progress) {
  const ReadOnceScope read_once;  // every run reads the config's descriptions and path files once
  const std::string text = read_config_text(path);
  const std::string default_name = default_config_name(path);
  LoadedConfig loaded;
  SweepProgress on_run;
  if (progress) on_run = [&](std::size_t done, std::size_t total) { progress(path, done, total); };
  loaded.sweep = load_sweep_from_string(text, path, default_name, overrides, on_run);
  if (!loaded.sweep) {
    YamlDocument doc = YamlDocument::from_string(text, path);
    for (const auto& o : overrides) doc.apply_override(o);
    loaded.config = parse_experiment(doc, default_name);
  }
  return loaded;
}

}  // namespace

JobPlan plan_jobs(const std::vector<std::string>& paths, const std::vector<std::string>& overrides,
                  const std::string& out, const std::optional<Shard>& shard, const PlanProgress& progress) {
  const ReadOnceScope read_once;  // a file several configs of the command name is read once
  JobPlan plan;
  std::set<std::string> names;
  std::size_t global = 0;  // run index over the whole command, for the shard
  bool stdin_named = false;
  for (const auto& path : paths) {
    if (default_config_name(path) != "stdin") continue;
    // A second read of standard input would find it empty: a default experiment, silently.
    if (stdin_named) throw ConfigError(fmt::format("{}: standard input is read once; give it once per command", path));
    stdin_named = true;
  }
  for (const auto& path : paths) {
    LoadedConfig loaded = load_config(path, overrides, progress);
    PlannedConfig c;
    c.path = path;
    c.is_sweep = loaded.sweep.has_value();
    c.name = c.is_sweep ? loaded.sweep->name : loaded.config.name;
    if (!names.insert(c.name).second) {
      throw ConfigError(fmt::format("{}: name: '{}' is used by another config of this command; names must differ", path, c.name));
    }
    c.dir = (fs::path(out) / c.name).string();
    c.first_job = plan.jobs.size();
    const std::size_t config_index = plan.configs.size();
    if (c.is_sweep) {
      Sweep& sweep = *loaded.sweep;
      c.plan = make_plan(sweep, overrides);
      c.run_count = sweep.runs.size();
      for (std::size_t r = 0; r < sweep.runs.size(); ++r, ++global) {
        SweepRun& run = sweep.runs[r];
        if (!shard || shard->contains(global)) {
          // The job takes the run's config over: each resolved config is held once.
          plan.jobs.push_back({std::move(run.config), (fs::path(c.dir) / run.id).string()});
          plan.owner.push_back(config_index);
          plan.sweep_index.push_back(r);
        } else {
          const ExperimentConfig dropped = std::move(run.config);  // another shard's: its hash is in the plan
        }
      }
    } else {
      if (!shard || shard->contains(global)) {
        plan.jobs.push_back({std::move(loaded.config), c.dir});
        plan.owner.push_back(config_index);
        plan.sweep_index.push_back(0);
      }
      ++global;
    }
    c.job_count = plan.jobs.size() - c.first_job;
    plan.configs.push_back(std::move(c));
  }
  return plan;
}

std::string sweep_csv_name(const std::optional<Shard>& shard) {
  return shard ? shard_csv_file(shard->index, shard->count) : std::string(kSweepCsvFile);
}

std::string sweep_provenance_name(const std::optional<Shard>& shard) {
  return shard ? fmt::format("provenance-shard-{}-of-{}.json", shard->index, shard->count) : std::string(kProvenanceFile);
}

void prepare_sweep_dirs(const JobPlan& plan, const std::optional<Shard>& shard) {
  for (const PlannedConfig& c : plan.configs) {
    if (!c.is_sweep) continue;
    std::error_code ec;
    fs::create_directories(c.dir, ec);
    if (ec) throw std::runtime_error(fmt::format("cannot create directory {}: {}", c.dir, ec.message()));
    remove_stale_temp_files(c.dir);  // of sweep-plan.yaml or sweep.csv, after a kill -9
    if (write_if_changed(fs::path(c.dir) / kSweepPlanFile, plan_yaml(c.plan))) {
      fs::remove(fs::path(c.dir) / kSweepCsvFile, ec);  // it vouched for the old plan
      fs::remove(fs::path(c.dir) / kSweepSummaryFile, ec);  // and this summarised it
      if (shard) fs::remove(fs::path(c.dir) / sweep_csv_name(shard), ec);
    }
  }
}

void discard_sweep_csv(const PlannedConfig& config, const std::optional<Shard>& shard) {
  std::error_code ec;
  fs::remove(fs::path(config.dir) / sweep_csv_name(shard), ec);
  if (!shard) fs::remove(fs::path(config.dir) / kSweepSummaryFile, ec);
}

}  // namespace fdcmac
