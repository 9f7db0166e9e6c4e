// The circle (lib/fdcmac/task/circle_path.hpp).
#include "fdcmac/task/circle_path.hpp"

#include <cmath>

#include "fdcmac/task/cartesian_path.hpp"

namespace fdcmac {

std::unique_ptr<PlaneTrajectory> make_circle_path(const CircleParams& params) {
  require_positive(params.radius, "CirclePath", "the radius");
  return angle_trajectory(params, "CirclePath", [c = params.center, r = params.radius](const ScalarReference& th) {
    const Vec2 radial(std::cos(th.s), std::sin(th.s));
    const Vec2 tangent(-radial(1), radial(0));
    return CartesianReference{c + r * radial, r * th.ds * tangent, r * th.dds * tangent - r * th.ds * th.ds * radial};
  });
}

}  // namespace fdcmac
