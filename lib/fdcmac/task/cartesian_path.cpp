// CartesianPath (lib/fdcmac/task/cartesian_path.hpp).
#include "fdcmac/task/cartesian_path.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace fdcmac {

namespace {

class LapFunctionPath final : public CartesianPath {
 public:
  LapFunctionPath(double lap_time, const char* who, std::function<CartesianReference(double)> at_lap_time)
      : CartesianPath(lap_time, who), at_lap_time_(std::move(at_lap_time)) {}

 protected:
  CartesianReference at_lap_time(double tl) const override { return at_lap_time_(tl); }

 private:
  std::function<CartesianReference(double)> at_lap_time_;
};

}  // namespace

double time_in_lap(double t, double lap_time, const char* who) {
  if (!std::isfinite(t) || t < 0.0) {
    throw std::invalid_argument(fmt::format("{}: time must be finite and >= 0, got {}", who, t));
  }
  return std::fmod(t, lap_time);  // exact, so every lap sees the same tl
}

void require_positive(double value, const char* who, const char* what) {
  if (!std::isfinite(value) || !(value > 0.0)) {
    throw std::invalid_argument(fmt::format("{}: {} must be finite and > 0, got {}", who, what, value));
  }
}

CartesianPath::CartesianPath(double lap_time, const char* who) : lap_time_(lap_time), who_(who) {
  require_positive(lap_time, who, "the lap time");
}

CartesianReference CartesianPath::cartesian(double t) const { return at_lap_time(time_in_lap(t, lap_time_, who_)); }

std::unique_ptr<PlaneTrajectory> lap_trajectory(double lap_time, const char* who,
                                                std::function<CartesianReference(double tl)> at_lap_time) {
  return std::make_unique<LapFunctionPath>(lap_time, who, std::move(at_lap_time));
}

}  // namespace fdcmac
