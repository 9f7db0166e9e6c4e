#include "fdcmac/experiment/run_directory.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/io/csv.hpp"
#include "fdcmac/io/file_reader.hpp"
#include "fdcmac/io/json.hpp"
#include "fdcmac/io/yaml_reader.hpp"
#include "fdcmac/sim/recorder.hpp"
#include "fdcmac/sim/simulator.hpp"

namespace fdcmac {
namespace {

namespace fs = std::filesystem;

// Thrown (and caught in check_run) for a file that does not belong to a complete run.
struct Incomplete : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// object[key], or null when `object` is not an object or has no such key.
const Json& member(const Json& object, const char* key) {
  static const Json none;
  if (!object.is_object()) return none;
  const auto it = object.find(key);
  return it == object.end() ? none : *it;
}

// The summary's final_iteration value against the CSV cell of the same column.
bool same_number(const Json& summary_value, const std::string& cell) {
  double v = 0;
  if (!parse_number(cell, v)) return false;
  if (summary_value.is_null()) return !std::isfinite(v);  // the JSON writer writes nan and inf as null
  return summary_value.is_number() && summary_value.get<double>() == v;
}

void check_iterations(const fs::path& csv, const Json& summary, RunCheck& out) {
  CsvRows rows;
  try {
    rows = parse_csv_rows(read_file(csv.string()));
  } catch (const std::exception& e) {
    throw Incomplete(fmt::format("{}: {}", csv.string(), e.what()));
  }
  const Json& recorded = member(summary, "iterations_recorded");
  const Json& final_iteration = member(summary, "final_iteration");
  if (!recorded.is_number_unsigned() && !recorded.is_number_integer()) {
    throw Incomplete(fmt::format("{}: no iterations_recorded", kSummaryFile));
  }
  if (!final_iteration.is_object()) throw Incomplete(fmt::format("{}: no final_iteration object", kSummaryFile));
  if (recorded.get<std::int64_t>() != static_cast<std::int64_t>(rows.rows.size())) {
    throw Incomplete(fmt::format("{}: {} data rows, but {} says iterations_recorded {}", csv.string(), rows.rows.size(),
                                 kSummaryFile, recorded.get<std::int64_t>()));
  }
  if (!rows.rows.empty()) {
    const auto& last = rows.rows.back();
    bool same = final_iteration.size() == rows.header.size();
    auto it = final_iteration.begin();
    for (std::size_t c = 0; same && c < rows.header.size(); ++c, ++it) {
      same = it.key() == rows.header[c] && same_number(it.value(), last[c]);
    }
    if (!same) throw Incomplete(fmt::format("{}: the last row is not the final_iteration of {}", csv.string(), kSummaryFile));
    out.final_row = last;
  } else if (!final_iteration.empty()) {
    throw Incomplete(fmt::format("{}: no data row, but {} has a final_iteration", csv.string(), kSummaryFile));
  }
  out.columns = std::move(rows.header);
}

// The data rows of trace.csv a complete run has: [lo, hi].
struct RowRange {
  std::int64_t lo = 0, hi = 0;
};

RowRange expected_trace_rows(const ExperimentConfig& config, const Json& divergence) {
  const SimulationOptions sim = simulation_options(config);
  RecorderOptions rec = sim.recorder;
  rec.lap_steps = steps_per_lap(config.lap_time(), config.sim.dt);
  rec.iterations = sim.iterations;
  if (!divergence.is_object()) {
    const std::int64_t rows = traced_rows(rec);
    return {rows, rows};
  }
  const Json& lap = member(divergence, "iteration");
  if (!lap.is_number_integer() || lap.get<std::int64_t>() < 1 || lap.get<std::int64_t>() > sim.iterations) {
    throw Incomplete(fmt::format("{}: divergence.iteration is not a lap of the run", kSummaryFile));
  }
  rec.iterations = static_cast<int>(lap.get<std::int64_t>()) - 1;
  const std::int64_t before = traced_rows(rec);
  rec.iterations += 1;
  return {before, traced_rows(rec)};
}

void check_trace(const fs::path& trace, RowRange rows) {
  std::int64_t lines = 0;
  char last = '\n';
  try {
    read_file_chunks(trace.string(), "file", kMaxInputFileBytes, [&](const char* data, std::size_t n) {
      lines += std::count(data, data + n, '\n');
      last = data[n - 1];
      return lines <= rows.hi + 1;  // more than a complete trace: stop reading
    });
  } catch (const std::exception& e) {
    throw Incomplete(e.what());
  }
  if (lines == 0 || last != '\n') throw Incomplete(fmt::format("{}: empty or not ending in a line break", trace.string()));
  const std::int64_t data_rows = lines - 1;
  if (data_rows < rows.lo || data_rows > rows.hi) {
    throw Incomplete(fmt::format("{}: {} data rows, but the config and {} imply {}", trace.string(), data_rows, kSummaryFile,
                                 rows.lo == rows.hi ? fmt::format("{}", rows.lo) : fmt::format("{} to {}", rows.lo, rows.hi)));
  }
}

// provenance.json says the run recorded no trace (run.trace_recorded false).
bool written_without_trace(const fs::path& provenance) {
  try {
    const Json j = parse_json(read_file(provenance.string()), provenance.string());
    const Json& recorded = member(member(j, "run"), "trace_recorded");
    return recorded.is_boolean() && !recorded.get<bool>();
  } catch (const std::exception&) {
    return false;  // no such file, or not JSON: the run is judged by its trace.csv
  }
}

// The status and the divergence record say the same: ok with null, diverged with an object.
void check_status(const fs::path& summary_path, const std::string& status, const Json& divergence) {
  if (status == "ok" && !divergence.is_null()) {
    throw Incomplete(fmt::format("{}: status ok, but a divergence is recorded", summary_path.string()));
  }
  if (status == "diverged" && !divergence.is_object()) {
    throw Incomplete(fmt::format("{}: status diverged, but no divergence is recorded", summary_path.string()));
  }
}

}  // namespace

namespace {

constexpr std::uint64_t kFnvOffset = 14695981039346656037ull;

std::uint64_t fnv1a(std::uint64_t h, const char* data, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    h ^= static_cast<unsigned char>(data[i]);
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

std::string config_text_hash(const std::string& yaml_text) {
  return fmt::format("{:016x}", fnv1a(kFnvOffset, yaml_text.data(), yaml_text.size()));
}

std::string config_content_hash(const std::string& yaml_text, const std::vector<std::string>& files) {
  std::uint64_t h = fnv1a(kFnvOffset, yaml_text.data(), yaml_text.size());
  for (const std::string& bytes : files) {
    const std::string size = fmt::format("{}", bytes.size());
    h = fnv1a(h, "", 1);
    h = fnv1a(h, size.data(), size.size());
    h = fnv1a(h, "", 1);
    h = fnv1a(h, bytes.data(), bytes.size());
  }
  return fmt::format("{:016x}", h);
}

RunCheck check_run(const std::string& dir, const std::string& hash, TraceRule trace) {
  RunCheck out;
  const fs::path root(dir);
  const fs::path summary_path = root / kSummaryFile;
  std::error_code ec;
  if (!fs::exists(summary_path, ec)) return out;  // not run (or interrupted before its summary)
  try {
    Json summary;
    try {
      summary = parse_json(read_file(summary_path.string()), summary_path.string());
    } catch (const std::exception& e) {
      throw Incomplete(e.what());
    }
    const Json& h = member(summary, "config_hash");
    if (!h.is_string()) throw Incomplete(fmt::format("{}: no config_hash", summary_path.string()));
    if (h.get<std::string>() != hash) {
      out.state = RunState::stale;
      return out;
    }
    const Json& status = member(summary, "status");
    if (!status.is_string() || (status != "ok" && status != "diverged" && status != "failed")) {
      throw Incomplete(fmt::format("{}: status is none of ok, diverged, failed", summary_path.string()));
    }
    const Json& divergence = member(summary, "divergence");
    check_status(summary_path, status.get<std::string>(), divergence);
    const fs::path config = root / kConfigFile;
    ExperimentConfig resolved;
    try {
      // The resolved config, read as a config (it names the copies beside it), hashed with them.
      const std::string text = read_file(config.string(), "config file", kMaxConfigBytes);
      resolved = parse_experiment(YamlDocument::from_string(text, config.string()), "run");
      std::vector<std::string> contents;
      for (ReferencedFile& f : referenced_files(resolved)) contents.push_back(std::move(f.bytes));
      if (config_content_hash(text, contents) != hash) {
        throw Incomplete(fmt::format("{}: not the config of config_hash {} (or a file it names was edited)", config.string(), hash));
      }
    } catch (const Incomplete&) {
      throw;
    } catch (const std::exception& e) {
      throw Incomplete(fmt::format("{}: {}", config.string(), e.what()));
    }
    check_iterations(root / kIterationsFile, summary, out);
    if (fs::exists(root / kTraceFile, ec) || !written_without_trace(root / kProvenanceFile)) {
      check_trace(root / kTraceFile, expected_trace_rows(resolved, divergence));
    } else if (trace == TraceRule::required) {
      throw Incomplete(fmt::format("{}: none, as the run was written without a trace (--no-trace)", (root / kTraceFile).string()));
    }
    out.status = status.get<std::string>();
    out.state = RunState::complete;
  } catch (const std::exception& e) {  // Incomplete, or what a file's content made a reader throw
    out = RunCheck{};
    out.problem = e.what();
  }
  return out;
}

}  // namespace fdcmac
