// CirclePath (lib/fdcmac/task/circle_path.hpp).
#include "fdcmac/task/circle_path.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace fdcmac {

ScalarReference lap_angle(double tl, double period, LapTiming timing, double start_angle, bool counter_clockwise) {
  const double turn = counter_clockwise ? 2.0 * kPi : -2.0 * kPi;
  const ScalarReference sigma = lap_phase(tl, period, timing);
  return ScalarReference{start_angle + turn * sigma.s, turn * sigma.ds, turn * sigma.dds};
}

CirclePath::CirclePath(const CircleParams& params)
    : CartesianPath(params.period, "CirclePath"), params_(params) {
  if (!std::isfinite(params.radius) || !(params.radius > 0.0)) {
    throw std::invalid_argument(fmt::format("CirclePath: the radius must be finite and > 0, got {}", params.radius));
  }
}

CartesianReference CirclePath::at_lap_time(double tl) const {
  const ScalarReference th = lap_angle(tl, params_.period, params_.timing, params_.start_angle, params_.counter_clockwise);
  const double r = params_.radius;
  const Vec2 radial(std::cos(th.s), std::sin(th.s));
  const Vec2 tangent(-radial(1), radial(0));
  return CartesianReference{params_.center + r * radial, r * th.ds * tangent,
                            r * th.dds * tangent - r * th.ds * th.ds * radial};
}

}  // namespace fdcmac
