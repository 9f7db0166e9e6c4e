// FilePath (lib/fdcmac/task/file_path.hpp).
#include "fdcmac/task/file_path.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/io/csv.hpp"

namespace fdcmac {

namespace {

const std::vector<std::string> kValueColumns{"t", "x", "y"};
const std::vector<std::string> kAllColumns{"t", "x", "y", "dx", "dy", "ddx", "ddy"};

PeriodicSpline spline(const PathSamples& s, const std::vector<double>& v, const std::vector<double>& dv,
                      const std::vector<double>& ddv, double period) {
  return PeriodicSpline(s.t, v, period, dv, ddv);
}

const PathSamples& checked(const FilePathParams& p) {
  const std::vector<double>& t = p.samples.t;
  if (!t.empty() && !(t.back() < p.period)) {
    throw std::invalid_argument(fmt::format("FilePath: the last sample at t = {} s is not before the lap end (period {} s)",
                                            t.back(), p.period));
  }
  return p.samples;
}

}  // namespace

PathSamples parse_path_samples(const std::string& text, const std::string& source) {
  CsvRows csv;
  try {
    csv = parse_csv_rows(text);
  } catch (const std::runtime_error& e) {
    throw std::invalid_argument(fmt::format("{}: {}", source, e.what()));
  }
  if (csv.header != kValueColumns && csv.header != kAllColumns) {
    throw std::invalid_argument(fmt::format("{}: line 1: expected the header 't,x,y' or 't,x,y,dx,dy,ddx,ddy', got '{}'", source,
                                            fmt::join(csv.header, ",")));
  }
  if (csv.rows.size() > kMaxPathFileRows) {
    throw std::invalid_argument(fmt::format("{}: expected at most {} data rows, got {}", source, kMaxPathFileRows, csv.rows.size()));
  }
  PathSamples s;
  std::vector<std::vector<double>*> columns{&s.t, &s.x, &s.y, &s.dx, &s.dy, &s.ddx, &s.ddy};
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    // Data row r + 1 is line r + 2 (after the header; the samples have no quoted line breaks).
    const std::string where = fmt::format("{}: data row {} (line {})", source, r + 1, r + 2);
    for (std::size_t c = 0; c < csv.header.size(); ++c) {
      double v = 0.0;
      if (!parse_number(csv.rows[r][c], v) || !std::isfinite(v)) {
        throw std::invalid_argument(fmt::format("{}, column '{}': expected a finite number, got '{}'", where, csv.header[c], csv.rows[r][c]));
      }
      columns[c]->push_back(v);
    }
    if (r == 0 && s.t[0] < 0.0) throw std::invalid_argument(fmt::format("{}, column 't': expected t >= 0, got {}", where, s.t[0]));
    if (r > 0 && !(s.t[r] > s.t[r - 1])) {
      throw std::invalid_argument(
          fmt::format("{}, column 't': expected times strictly increasing, got {} after {}", where, s.t[r], s.t[r - 1]));
    }
  }
  if (s.t.size() < 3) throw std::invalid_argument(fmt::format("{}: expected at least 3 data rows, got {}", source, s.t.size()));
  return s;
}

FilePath::FilePath(const FilePathParams& params)
    : CartesianPath(params.period, "FilePath"),
      x_(spline(checked(params), params.samples.x, params.samples.dx, params.samples.ddx, params.period)),
      y_(spline(params.samples, params.samples.y, params.samples.dy, params.samples.ddy, params.period)),
      t_(params.samples.t) {}

CartesianReference FilePath::at_lap_time(double tl) const {
  const ScalarReference x = x_.at(tl);
  const ScalarReference y = y_.at(tl);
  return CartesianReference{Vec2(x.s, y.s), Vec2(x.ds, y.ds), Vec2(x.dds, y.dds)};
}

}  // namespace fdcmac
