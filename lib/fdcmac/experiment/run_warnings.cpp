// Warnings a run's laps give beside its status (run_warnings.hpp).
#include "fdcmac/experiment/run_warnings.hpp"

#include <fmt/format.h>

#include "fdcmac/io/csv.hpp"

namespace fdcmac {
namespace {

constexpr const char* kDomainKeys = "controller.cmac_m.domain and controller.cmac_f.domain set them";

// The laps (0-based rows) whose `column` is > 0; empty when the run has no such column.
std::vector<std::size_t> laps_over_zero(const Table& iterations, const std::string& column) {
  std::vector<std::size_t> laps;
  const std::size_t c = iterations.column(column);
  if (c == iterations.columns.size()) return laps;
  for (std::size_t k = 0; k < iterations.rows(); ++k) {
    if (iterations.at(k, c) > 0.0) laps.push_back(k);
  }
  return laps;
}

}  // namespace

std::optional<std::string> cmac_clamp_warning(const std::string& run, const Table& iterations) {
  const std::vector<std::size_t> laps = laps_over_zero(iterations, "clamped_inputs");
  if (laps.empty()) return std::nullopt;
  return fmt::format("warning: {}: lap {} clamped {} CMAC inputs to their domain ({} of {} laps clamped; {})", run,
                     laps[0] + 1, iterations.at(laps[0], iterations.column("clamped_inputs")), laps.size(),
                     iterations.rows(), kDomainKeys);
}

std::optional<std::string> velocity_limit_warning(const std::string& run, const Table& iterations) {
  const std::vector<std::size_t> laps = laps_over_zero(iterations, "velocity_over_limit_time_s");
  if (laps.empty()) return std::nullopt;
  const std::size_t k = laps[0];
  return fmt::format("warning: {}: in lap {} a joint moved faster than the description's velocity limit for {:.4g} s, "
                     "at most {:.4g} times it ({} of {} laps did; max_velocity_limit_ratio, velocity_over_limit_time_s)",
                     run, k + 1, iterations.at(k, iterations.column("velocity_over_limit_time_s")),
                     iterations.at(k, iterations.column("max_velocity_limit_ratio")), laps.size(), iterations.rows());
}

std::vector<std::string> run_warnings(const std::string& run, const Table& iterations) {
  std::vector<std::string> out;
  for (const auto& w : {cmac_clamp_warning(run, iterations), velocity_limit_warning(run, iterations)}) {
    if (w) out.push_back(*w);
  }
  return out;
}

std::vector<std::string> sweep_warnings(const std::string& sweep, const std::string& sweep_csv) {
  const CsvRows csv = parse_csv_rows(sweep_csv);
  const std::size_t status = csv.column("status"), dir = csv.column("run_dir");
  struct Kind {
    std::size_t column, detail;
    std::size_t runs = 0, first = 0;
  };
  Kind clamped{csv.column("clamped_inputs"), csv.column("clamped_inputs")};
  Kind fast{csv.column("velocity_over_limit_time_s"), csv.column("max_velocity_limit_ratio")};
  std::size_t judged = 0;
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    const auto& row = csv.rows[r];
    if (status == csv.header.size() || (row[status] != "ok" && row[status] != "failed")) continue;
    ++judged;
    for (Kind* k : {&clamped, &fast}) {
      double v = 0.0;
      if (k->column < row.size() && parse_number(row[k->column], v) && v > 0.0 && k->runs++ == 0) k->first = r;
    }
  }
  auto id = [&](const Kind& k) { return dir < csv.header.size() ? csv.rows[k.first][dir] : std::string(); };
  auto value = [&](const Kind& k, std::size_t c) {
    double v = 0.0;
    return c < csv.header.size() && parse_number(csv.rows[k.first][c], v) ? v : 0.0;
  };
  std::vector<std::string> out;
  if (clamped.runs > 0) {
    out.push_back(fmt::format("warning: {}: {} of {} runs clamped CMAC inputs to their domain in their last lap (first: {}, "
                              "{} inputs; {})", sweep, clamped.runs, judged, id(clamped), value(clamped, clamped.column),
                              kDomainKeys));
  }
  if (fast.runs > 0) {
    out.push_back(fmt::format("warning: {}: {} of {} runs moved a joint faster than the description's velocity limit in "
                              "their last lap (first: {}, for {:.4g} s, at most {:.4g} times it)", sweep, fast.runs, judged,
                              id(fast), value(fast, fast.column), value(fast, fast.detail)));
  }
  return out;
}

}  // namespace fdcmac
