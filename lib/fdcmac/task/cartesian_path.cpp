// CartesianPath (lib/fdcmac/task/cartesian_path.hpp).
#include "fdcmac/task/cartesian_path.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/task/path_ik.hpp"

namespace fdcmac {

double time_in_lap(double t, double lap_time, const char* who) {
  if (!std::isfinite(t) || t < 0.0) {
    throw std::invalid_argument(fmt::format("{}: time must be finite and >= 0, got {}", who, t));
  }
  return std::fmod(t, lap_time);  // exact, so every lap sees the same tl
}

CartesianPath::CartesianPath(const ArmParams& arm, double lap_time, const char* who)
    : arm_(arm), lap_time_(lap_time), who_(who) {
  Arm{arm};  // validates the link lengths
  if (!std::isfinite(lap_time) || !(lap_time > 0.0)) {
    throw std::invalid_argument(fmt::format("{}: the lap time must be finite and > 0, got {}", who, lap_time));
  }
}

CartesianReference CartesianPath::cartesian(double t) const { return at_lap_time(time_in_lap(t, lap_time_, who_)); }

JointReference CartesianPath::joint(double t) const { return joint_reference(arm_, cartesian(t)); }

}  // namespace fdcmac
