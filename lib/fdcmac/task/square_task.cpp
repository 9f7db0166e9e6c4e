// SquareTask: the square reference trajectory and its joint-space image (SPEC §2, ch. 4.2).
#include "fdcmac/task/square_task.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/model/arm_kinematics.hpp"
#include "fdcmac/task/cartesian_path.hpp"
#include "fdcmac/task/side_profile.hpp"

namespace fdcmac {

namespace {

// Throws std::domain_error saying which point and why if p is not trackable.
void check_path_point(const ArmParams& arm, const Vec2& p, int side) {
  Vec2 q;
  try {
    q = inverse_kinematics(arm, p);
  } catch (const std::domain_error& e) {
    throw std::domain_error(
        fmt::format("SquareTask: side {} of the square is not trackable: {}", side, e.what()));
  }
  if (!(std::abs(std::sin(q(1))) >= SquareTask::kMinAbsSinQ2)) {
    throw std::domain_error(fmt::format(
        "SquareTask: side {} of the square passes point ({}, {}) where the arm is near-singular: "
        "q2 = {} rad, |sin q2| = {} < {}",
        side, p(0), p(1), q(1), std::abs(std::sin(q(1))), SquareTask::kMinAbsSinQ2));
  }
}

// Whether the path was already found trackable: it depends on the square's geometry and the
// link lengths alone, so a sweep that varies neither (payload, gains, …) need not sample the
// same 4000 points for every run — they were ~60% of planning a sweep run. Per thread, the
// last geometry that passed; a failing one is sampled again, for its message.
struct PathKey {
  double cx, cy, side, l1, l2;
  bool ccw;
  bool operator==(const PathKey& o) const {
    return cx == o.cx && cy == o.cy && side == o.side && l1 == o.l1 && l2 == o.l2 && ccw == o.ccw;
  }
};
thread_local PathKey g_last_trackable{0, 0, 0, 0, 0, false};  // side 0 is never valid

}  // namespace

SquareTask::SquareTask(const SquareTaskParams& params, const ArmParams& arm)
    : IkPath(arm), params_(params) {
  require_positive(params.side, "SquareTask", "SquareTaskParams.side");
  require_positive(params.accel, "SquareTask", "SquareTaskParams.accel");
  require_positive(params.section_time, "SquareTask", "SquareTaskParams.section_time");
  if (!params.center.allFinite()) {
    throw std::invalid_argument(fmt::format("SquareTask: SquareTaskParams.center must be finite, "
                                            "got ({}, {})",
                                            params.center(0), params.center(1)));
  }
  // Each side is covered by accelerating, cruising and decelerating for T each: 2 a T².
  const double implied = 2.0 * params.accel * params.section_time * params.section_time;
  if (!(std::abs(params.side - implied) <= 1e-9 * params.side)) {
    throw std::invalid_argument(fmt::format(
        "SquareTask: side = {} m is inconsistent with accel = {} m/s^2 and section_time = {} s, "
        "which imply side = 2*accel*section_time^2 = {} m",
        params.side, params.accel, params.section_time, implied));
  }

  // CCW: +x, +y, −x, −y; CW: +y, +x, −y, −x (SPEC §2).
  const Vec2 ccw[4] = {Vec2(1, 0), Vec2(0, 1), Vec2(-1, 0), Vec2(0, -1)};
  const Vec2 cw[4] = {Vec2(0, 1), Vec2(1, 0), Vec2(0, -1), Vec2(-1, 0)};
  const double half = 0.5 * params.side;
  corners_[0] = params.center + Vec2(-half, -half);
  for (int k = 0; k < 4; ++k) {
    directions_[k] = params.counter_clockwise ? ccw[k] : cw[k];
    if (k > 0) {
      corners_[k] = corners_[k - 1] + params.side * directions_[k - 1];
    }
  }

  // Sides are straight segments, so sampling them in arc length (not time) covers them evenly.
  // 1000 samples per side: at the default side this is 0.2 mm apart.
  constexpr int kSamples = 1000;
  const PathKey key{params.center(0), params.center(1), params.side, arm.l1, arm.l2, params.counter_clockwise};
  if (key == g_last_trackable) return;
  for (int k = 0; k < 4; ++k) {
    for (int i = 0; i < kSamples; ++i) {
      const double s = params.side * static_cast<double>(i) / kSamples;
      check_path_point(arm_, corners_[k] + s * directions_[k], k);
    }
  }
  g_last_trackable = key;
}

Vec2 SquareTask::corner(int k) const {
  if (k < 0 || k > 3) {
    throw std::out_of_range(fmt::format("SquareTask::corner: index {} not in 0..3", k));
  }
  return corners_[k];
}

CartesianReference SquareTask::cartesian(double t) const {
  const double tl = time_in_lap(t, lap_time(), "SquareTask");
  const SideTime st = locate_side(tl, params_.section_time, 4);
  const ScalarReference s = side_profile(st.section, st.u, params_.accel, params_.section_time);
  const Vec2& d = directions_[st.side];
  return CartesianReference{corners_[st.side] + s.s * d, s.ds * d, s.dds * d};
}

}  // namespace fdcmac
