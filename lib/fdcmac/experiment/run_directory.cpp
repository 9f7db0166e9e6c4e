#include "fdcmac/experiment/run_directory.hpp"

#include <cmath>
#include <cstdint>
#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/io/csv.hpp"
#include "fdcmac/io/file_reader.hpp"
#include "fdcmac/io/json.hpp"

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

void check_trace(const fs::path& trace) {
  std::string text;
  try {
    text = read_file(trace.string());
  } catch (const std::exception& e) {
    throw Incomplete(e.what());
  }
  if (text.empty() || text.back() != '\n') throw Incomplete(fmt::format("{}: empty or not ending in a line break", trace.string()));
}

}  // namespace

std::string config_text_hash(const std::string& yaml_text) {
  std::uint64_t h = 14695981039346656037ull;
  for (unsigned char ch : yaml_text) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  return fmt::format("{:016x}", h);
}

RunCheck check_run(const std::string& dir, const std::string& hash) {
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
    const fs::path config = root / kConfigFile;
    try {
      if (config_text_hash(read_file(config.string())) != hash) {
        throw Incomplete(fmt::format("{}: not the config of config_hash {}", config.string(), hash));
      }
    } catch (const FileReadError& e) {
      throw Incomplete(e.what());
    }
    check_iterations(root / kIterationsFile, summary, out);
    check_trace(root / kTraceFile);
    out.status = status.get<std::string>();
    out.state = RunState::complete;
  } catch (const Incomplete& e) {
    out = RunCheck{};
    out.problem = e.what();
  }
  return out;
}

RunState run_state(const std::string& dir, const std::string& hash) { return check_run(dir, hash).state; }

}  // namespace fdcmac
