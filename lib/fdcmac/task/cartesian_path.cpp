// CartesianPath (lib/fdcmac/task/cartesian_path.hpp).
#include "fdcmac/task/cartesian_path.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace fdcmac {

double time_in_lap(double t, double lap_time, const char* who) {
  if (!std::isfinite(t) || t < 0.0) {
    throw std::invalid_argument(fmt::format("{}: time must be finite and >= 0, got {}", who, t));
  }
  return std::fmod(t, lap_time);  // exact, so every lap sees the same tl
}

CartesianPath::CartesianPath(double lap_time, const char* who) : lap_time_(lap_time), who_(who) {
  if (!std::isfinite(lap_time) || !(lap_time > 0.0)) {
    throw std::invalid_argument(fmt::format("{}: the lap time must be finite and > 0, got {}", who, lap_time));
  }
}

CartesianReference CartesianPath::cartesian(double t) const { return at_lap_time(time_in_lap(t, lap_time_, who_)); }

}  // namespace fdcmac
