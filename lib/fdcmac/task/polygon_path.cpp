// PolygonPath (lib/fdcmac/task/polygon_path.hpp).
#include "fdcmac/task/polygon_path.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/task/side_profile.hpp"

namespace fdcmac {

namespace {
double polygon_lap(const PolygonParams& p) { return 3.0 * p.section_time * static_cast<double>(p.corners.size()); }
}  // namespace

PolygonPath::PolygonPath(const PolygonParams& params)
    : CartesianPath(polygon_lap(params), "PolygonPath"), params_(params) {
  const std::size_t n = params.corners.size();
  if (n < 3) throw std::invalid_argument(fmt::format("PolygonPath: expected at least 3 corners, got {}", n));
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = params.corners[k];
    const Vec2& b = params.corners[(k + 1) % n];
    if (!a.allFinite()) throw std::invalid_argument(fmt::format("PolygonPath: corner {} is not finite", k + 1));
    const double length = (b - a).norm();
    if (!(length > 0.0)) {
      throw std::invalid_argument(fmt::format("PolygonPath: corners {} and {} are the same point ({}, {})", k + 1,
                                              (k + 1) % n + 1, a(0), a(1)));
    }
    directions_.push_back((b - a) / length);
    accel_.push_back(length / (2.0 * params.section_time * params.section_time));  // L = 2 a T²
  }
}

CartesianReference PolygonPath::at_lap_time(double tl) const {
  const SideTime st = locate_side(tl, params_.section_time, static_cast<int>(params_.corners.size()));
  const std::size_t k = static_cast<std::size_t>(st.side);
  const ScalarReference s = side_profile(st.section, st.u, accel_[k], params_.section_time);
  const Vec2& d = directions_[k];
  return CartesianReference{params_.corners[k] + s.s * d, s.ds * d, s.dds * d};
}

}  // namespace fdcmac
