// WaypointsPath (lib/fdcmac/task/waypoints_path.hpp).
#include "fdcmac/task/waypoints_path.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/task/min_jerk.hpp"

namespace fdcmac {

std::vector<double> equal_times(std::size_t n, double period) {
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = period * static_cast<double>(i) / static_cast<double>(n);
  return t;
}

WaypointsPath::WaypointsPath(const WaypointsParams& params, const ArmParams& arm)
    : CartesianPath(arm, params.period, "WaypointsPath"), params_(params) {
  const std::size_t n = params.points.size();
  if (n < 3) throw std::invalid_argument(fmt::format("WaypointsPath: expected at least 3 points, got {}", n));
  if (params.times.size() != n) {
    throw std::invalid_argument(fmt::format("WaypointsPath: expected one time per point ({}), got {}", n, params.times.size()));
  }
  if (params.times[0] != 0.0) {
    throw std::invalid_argument(fmt::format("WaypointsPath: the first point's time must be 0, got {}", params.times[0]));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!params.points[i].allFinite()) throw std::invalid_argument(fmt::format("WaypointsPath: point {} is not finite", i + 1));
    const double next = i + 1 < n ? params.times[i + 1] : params.period;
    if (!(next > params.times[i])) {
      throw std::invalid_argument(fmt::format("WaypointsPath: times must increase and stay below the period {} s: "
                                              "point {} at {} s, then {} s",
                                              params.period, i + 1, params.times[i], next));
    }
  }
}

CartesianReference WaypointsPath::at_lap_time(double tl) const {
  const std::vector<double>& t = params_.times;
  const std::size_t n = t.size();
  // The segment whose start is the last time ≤ tl.
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), tl) - t.begin()) - 1;
  const double start = t[i];
  const double duration = (i + 1 < n ? t[i + 1] : params_.period) - start;
  const Vec2 from = params_.points[i];
  const Vec2 span = params_.points[(i + 1) % n] - from;
  const ScalarReference m = min_jerk((tl - start) / duration);
  return CartesianReference{from + m.s * span, (m.ds / duration) * span, (m.dds / (duration * duration)) * span};
}

}  // namespace fdcmac
