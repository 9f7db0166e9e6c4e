// The square's rest-to-rest side profile (SPEC §2, thesis ch. 4.2), shared by the square and
// the polygon: a lap of `sides` straight sides, each three sections of T (accelerate at +a,
// cruise at aT, decelerate at −a), so a side of length L needs a = L / (2T²):
//   s(u) = ½ a u²                        section 0, u ∈ [0, T]
//        = ½ a T² + a T u                section 1
//        = 3/2 a T² + a T u − ½ a u²     section 2
#pragma once

#include "fdcmac/task/scalar_reference.hpp"

namespace fdcmac {

struct SideTime {
  int side = 0;     // 0 … sides − 1
  int section = 0;  // 0 accelerate, 1 cruise, 2 decelerate
  double u = 0;     // s into the section, in [0, T]
};

// Where tl ∈ [0, 3·T·sides] falls. Clamped: tl / T can round up to 3·sides just below the lap
// end, or land one section off at a boundary; the profile is continuous there, so either
// neighbour is correct.
SideTime locate_side(double tl, double section_time, int sides);

// Distance along the side, speed and acceleration (m, m/s, m/s²) at u into `section`.
ScalarReference side_profile(int section, double u, double accel, double section_time);

}  // namespace fdcmac
