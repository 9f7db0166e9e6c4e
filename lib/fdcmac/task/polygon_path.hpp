// The polygon: a closed polygon through corner points P_0 … P_{n−1} (n ≥ 3), back to P_0, each
// side with the square's rest-to-rest profile (side_profile.hpp) over three sections of T, so
// the arm stops at every corner; side k has a_k = |P_{k+1} − P_k| / (2T²). Lap = 3·T·n.
//   p = P_k + s(u) d_k,  ṗ = ṡ d_k,  p̈ = s̈ d_k     (d_k the unit vector of side k)
// The square of SPEC §2 is the polygon of its four corners with the same T.
#pragma once

#include <memory>
#include <vector>

#include "fdcmac/task/plane_trajectory.hpp"

namespace fdcmac {

struct PolygonParams {
  std::vector<Vec2> corners;  // m, in the order visited
  double section_time = 1.0;  // s, each of the three sections of a side
};

// Throws std::invalid_argument for fewer than 3 corners, a non-finite corner, two consecutive
// equal corners (a side of length 0) or an invalid section_time.
std::unique_ptr<PlaneTrajectory> make_polygon_path(const PolygonParams& params);

}  // namespace fdcmac
