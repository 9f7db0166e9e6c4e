// FilePath: an end-effector path sampled in a CSV file — header `t,x,y` or
// `t,x,y,dx,dy,ddx,ddy` (s, m, m/s, m/s²), rows at 0 ≤ t_0 < t_1 < … < t_{n−1} < T, n ≥ 3 —
// interpolated by a C² periodic spline of period T (periodic_spline.hpp): with values only, the
// periodic cubic spline, whose ṗ and p̈ are the spline's derivatives (p̈ piecewise linear, not
// the sampled curve's own); with derivative columns, the quintic Hermite interpolant through the
// given values and derivatives.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "fdcmac/task/cartesian_path.hpp"
#include "fdcmac/task/periodic_spline.hpp"

namespace fdcmac {

struct PathSamples {
  std::vector<double> t, x, y;
  std::vector<double> dx, dy, ddx, ddy;  // empty when the file has only t, x, y
};

// Parses the CSV text (io/csv). Throws std::invalid_argument naming `source`, the data row and
// its line, and the column: a header other than the two above, a cell that is not a finite
// number, fewer than 3 or more than kMaxPathFileRows rows, a negative first time, or times not strictly increasing.
PathSamples parse_path_samples(const std::string& text, const std::string& source);

// A path file's size limit, as a config's (docs/reliability.md "Limits"): a larger file, an
// endless pipe or /dev/zero is refused when the config is read.
inline constexpr std::size_t kMaxPathFileBytes = std::size_t{16} << 20;
// At most this many samples: the load-time check samples each piece (path_check.hpp).
inline constexpr std::size_t kMaxPathFileRows = 100000;

struct FilePathParams {
  std::string file;      // as configured (relative to the config file)
  double period = 12.0;  // s, one lap; must exceed the last sample's time
  PathSamples samples;   // read at load
  // The file's bytes, read once: parsed into `samples`, part of the config hash and copied into
  // the run directory as `copy`, the name the resolved config.yaml gives (so it runs as is, and
  // an edited file is a different config).
  std::string text;
  std::string copy;
};

class FilePath : public CartesianPath {
 public:
  // Throws std::invalid_argument if the last sample is not before the period (or as
  // PeriodicSpline does).
  FilePath(const FilePathParams& params);

 std::vector<double> segment_starts() const override { return t_; }

 protected:
  CartesianReference at_lap_time(double tl) const override;

 private:
  PeriodicSpline x_, y_;
  std::vector<double> t_;  // the samples' times
};

}  // namespace fdcmac
