// A seeded random closed minimum-jerk path (the generalization study's unseen path): `count`
// points drawn uniformly in the disk of radius R about c, ordered by angle about c (so the
// path is star-shaped and does not cross itself) — after a given start point, if any, from
// the start's angle on (so a path scheduled after another can begin where that one stopped) —
// reached at equal times over the lap, joined
// by rest-to-rest minimum-jerk segments (waypoints_path.hpp, profile `stop`, not the waypoints
// path's default `spline`: the stored results/beyond/f_* were made with it). The draw uses SplitMix64 and its
// own mapping to [0, 1) (not std::uniform_real_distribution, whose output the standard leaves
// to the library), so a seed gives the same path on every platform.
#pragma once

#include <cstdint>

#include "fdcmac/task/waypoints_path.hpp"

namespace fdcmac {

struct RandomPathParams {
  Vec2 center{0.0, 1.2};   // m
  double radius = 0.1;     // m, R
  long long count = 6;     // points, ≥ 3
  double period = 12.0;    // s
  std::uint64_t seed = 1;
  bool has_start = false;  // the first point is `start`, then the `count` drawn points
  Vec2 start{0.0, 0.0};    // m
};

// The waypoints of the random path (points and equal times). Throws std::invalid_argument if
// count < 3 or the radius is not finite and > 0.
WaypointsParams random_waypoints(const RandomPathParams& params);

}  // namespace fdcmac
