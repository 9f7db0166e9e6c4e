// The polygon (lib/fdcmac/task/polygon_path.hpp).
#include "fdcmac/task/polygon_path.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/task/cartesian_path.hpp"
#include "fdcmac/task/side_profile.hpp"

namespace fdcmac {

std::unique_ptr<PlaneTrajectory> make_polygon_path(const PolygonParams& params) {
  const std::size_t n = params.corners.size();
  require_positive(params.section_time, "PolygonPath", "the section time");
  if (n < 3) throw std::invalid_argument(fmt::format("PolygonPath: expected at least 3 corners, got {}", n));
  std::vector<Vec2> directions;  // unit vector of side k
  std::vector<double> accel;     // m/s², a_k
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2& a = params.corners[k];
    const Vec2& b = params.corners[(k + 1) % n];
    if (!a.allFinite()) throw std::invalid_argument(fmt::format("PolygonPath: corner {} is not finite", k + 1));
    const double length = (b - a).norm();
    if (!(length > 0.0)) {
      throw std::invalid_argument(fmt::format("PolygonPath: corners {} and {} are the same point ({}, {})", k + 1,
                                              (k + 1) % n + 1, a(0), a(1)));
    }
    directions.push_back((b - a) / length);
    accel.push_back(length / (2.0 * params.section_time * params.section_time));  // L = 2 a T²
  }
  const double lap = 3.0 * params.section_time * static_cast<double>(n);
  return lap_trajectory(lap, "PolygonPath", [params, directions, accel](double tl) {
    const SideTime st = locate_side(tl, params.section_time, static_cast<int>(params.corners.size()));
    const std::size_t k = static_cast<std::size_t>(st.side);
    const ScalarReference s = side_profile(st.section, st.u, accel[k], params.section_time);
    const Vec2& d = directions[k];
    return CartesianReference{params.corners[k] + s.s * d, s.ds * d, s.dds * d};
  });
}

}  // namespace fdcmac
