// The lemniscate of Gerono (lib/fdcmac/task/figure_eight_path.hpp).
#include "fdcmac/task/figure_eight_path.hpp"

#include <cmath>

#include "fdcmac/task/cartesian_path.hpp"

namespace fdcmac {

std::unique_ptr<PlaneTrajectory> make_figure_eight_path(const FigureEightParams& params) {
  require_positive(params.half_width, "FigureEightPath", "half_width");
  return angle_trajectory(params, "FigureEightPath", [c = params.center, a = params.half_width](const ScalarReference& th) {
    const double s1 = std::sin(th.s), c1 = std::cos(th.s);
    const double s2 = std::sin(2.0 * th.s), c2 = std::cos(2.0 * th.s);
    const Vec2 first(c1, c2);           // d/dθ of [sin θ, ½ sin 2θ]
    const Vec2 second(-s1, -2.0 * s2);  // d²/dθ²
    return CartesianReference{c + a * Vec2(s1, 0.5 * s2), a * th.ds * first, a * th.dds * first + a * th.ds * th.ds * second};
  });
}

}  // namespace fdcmac
