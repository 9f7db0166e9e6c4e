// FilePath: an end-effector path sampled in a CSV file — header `t,x,y` or
// `t,x,y,dx,dy,ddx,ddy` (s, m, m/s, m/s²), rows at 0 ≤ t_0 < t_1 < … < t_{n−1} < T, n ≥ 3 —
// interpolated by a C² periodic spline of period T (periodic_spline.hpp): with values only, the
// periodic cubic spline, whose ṗ and p̈ are the spline's derivatives (p̈ piecewise linear, not
// the sampled curve's own); with derivative columns, the quintic Hermite interpolant through the
// given values and derivatives.
#pragma once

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
// number, fewer than 3 rows, a negative first time, or times not strictly increasing.
PathSamples parse_path_samples(const std::string& text, const std::string& source);

struct FilePathParams {
  std::string file;      // as configured (relative to the config file)
  double period = 12.0;  // s, one lap; must exceed the last sample's time
  PathSamples samples;   // read at load
};

class FilePath : public CartesianPath {
 public:
  // Throws std::invalid_argument if the last sample is not before the period (or as
  // PeriodicSpline does).
  FilePath(const FilePathParams& params, const ArmParams& arm);

 protected:
  CartesianReference at_lap_time(double tl) const override;

 private:
  PeriodicSpline x_, y_;
};

}  // namespace fdcmac
