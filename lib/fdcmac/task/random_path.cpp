// The seeded random closed minimum-jerk path (lib/fdcmac/task/random_path.hpp).
#include "fdcmac/task/random_path.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/task/cartesian_path.hpp"

namespace fdcmac {

namespace {

// SplitMix64 (Steele, Lea & Flood 2014): a full-period 64-bit generator.
std::uint64_t splitmix64(std::uint64_t& state) {
  std::uint64_t z = (state += 0x9e3779b97f4a7c15ULL);
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The top 53 bits as a double in [0, 1).
double unit(std::uint64_t& state) { return static_cast<double>(splitmix64(state) >> 11) * 0x1.0p-53; }

}  // namespace

WaypointsParams random_waypoints(const RandomPathParams& params) {
  if (params.count < 3) throw std::invalid_argument(fmt::format("random path: expected at least 3 points, got {}", params.count));
  require_positive(params.radius, "random path", "the radius");
  std::uint64_t state = params.seed;
  struct Polar {
    double angle, r;
  };
  std::vector<Polar> drawn;
  for (long long i = 0; i < params.count; ++i) {
    // Uniform in the disk: r = R √u (area grows like r²), angle uniform.
    const double r = params.radius * std::sqrt(unit(state));
    const double angle = 2.0 * kPi * unit(state);
    drawn.push_back({angle, r});
  }
  // Visited in order of angle, from the start point's angle when there is one.
  const Vec2 from_start = params.start - params.center;
  const double first = params.has_start ? std::atan2(from_start(1), from_start(0)) : 0.0;
  auto turn = [first](const Polar& p) {
    const double a = std::fmod(p.angle - first, 2.0 * kPi);
    return a < 0.0 ? a + 2.0 * kPi : a;
  };
  std::sort(drawn.begin(), drawn.end(), [&](const Polar& a, const Polar& b) { return turn(a) < turn(b); });
  WaypointsParams w;
  w.period = params.period;
  w.profile = WaypointsProfile::stop;  // rest at every point: the stored f_* results were made so
  if (params.has_start) w.points.push_back(params.start);
  for (const Polar& d : drawn) w.points.push_back(params.center + d.r * Vec2(std::cos(d.angle), std::sin(d.angle)));
  w.times = equal_times(w.points.size(), params.period);
  return w;
}

}  // namespace fdcmac
