// The rest-to-rest side profile of the square and the polygon (lib/fdcmac/task/side_profile.hpp).
#include "fdcmac/task/side_profile.hpp"

#include <algorithm>
#include <cmath>

namespace fdcmac {

SideTime locate_side(double tl, double section_time, int sides) {
  const double big_t = section_time;
  const int n = std::clamp(static_cast<int>(std::floor(tl / big_t)), 0, 3 * sides - 1);
  SideTime st;
  st.side = n / 3;
  st.section = n % 3;
  st.u = std::clamp(tl - n * big_t, 0.0, big_t);
  return st;
}

ScalarReference side_profile(int section, double u, double accel, double section_time) {
  const double a = accel;
  const double big_t = section_time;
  ScalarReference r;
  switch (section) {
    case 0:  // accelerate from rest
      r.s = 0.5 * a * u * u;
      r.ds = a * u;
      r.dds = a;
      break;
    case 1:  // cruise at a T
      r.s = 0.5 * a * big_t * big_t + a * big_t * u;
      r.ds = a * big_t;
      r.dds = 0.0;
      break;
    default:  // decelerate to rest at the next corner
      r.s = 1.5 * a * big_t * big_t + a * big_t * u - 0.5 * a * u * u;
      r.ds = a * big_t - a * u;
      r.dds = -a;
      break;
  }
  return r;
}

}  // namespace fdcmac
