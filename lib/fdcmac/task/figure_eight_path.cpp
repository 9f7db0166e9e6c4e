// FigureEightPath, the lemniscate of Gerono (lib/fdcmac/task/figure_eight_path.hpp).
#include "fdcmac/task/figure_eight_path.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/task/circle_path.hpp"

namespace fdcmac {

FigureEightPath::FigureEightPath(const FigureEightParams& params)
    : CartesianPath(params.period, "FigureEightPath"), params_(params) {
  if (!std::isfinite(params.half_width) || !(params.half_width > 0.0)) {
    throw std::invalid_argument(
        fmt::format("FigureEightPath: half_width must be finite and > 0, got {}", params.half_width));
  }
}

CartesianReference FigureEightPath::at_lap_time(double tl) const {
  const ScalarReference th = lap_angle(tl, params_.period, params_.timing, params_.start_angle, params_.counter_clockwise);
  const double a = params_.half_width;
  const double s1 = std::sin(th.s), c1 = std::cos(th.s);
  const double s2 = std::sin(2.0 * th.s), c2 = std::cos(2.0 * th.s);
  const Vec2 first(c1, c2);           // d/dθ of [sin θ, ½ sin 2θ]
  const Vec2 second(-s1, -2.0 * s2);  // d²/dθ²
  return CartesianReference{params_.center + a * Vec2(s1, 0.5 * s2), a * th.ds * first,
                            a * th.dds * first + a * th.ds * th.ds * second};
}

}  // namespace fdcmac
