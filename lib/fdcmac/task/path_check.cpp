// The load-time check of a path (lib/fdcmac/task/path_check.hpp).
#include "fdcmac/task/path_check.hpp"

#include <cmath>

#include <fmt/format.h>

namespace fdcmac {

namespace {

void check_sample(const Path& path, const PathLimits& limits, double t) {
  const CartesianReference c = path.cartesian(t);
  auto fail = [&](const std::string& why) {
    throw std::domain_error(fmt::format("at t = {} s, p = ({}, {}) m: {}", t, c.p(0), c.p(1), why));
  };
  if (!c.p.allFinite() || !c.dp.allFinite() || !c.ddp.allFinite()) fail("the reference is not finite");
  JointReference j;
  try {
    j = path.joint(t);
  } catch (const std::domain_error& e) {
    fail(fmt::format("not reachable on the IK branch q1 in [0, pi], q2 in [-pi, 0] ({})", e.what()));
  }
  const double margin = std::abs(std::sin(j.q(1)));
  if (!(margin >= limits.min_abs_sin_q2)) {
    fail(fmt::format("too near the singularity: q2 = {} rad, |sin q2| = {} < {} (min_abs_sin_q2)", j.q(1), margin,
                     limits.min_abs_sin_q2));
  }
  if (!(c.dp.norm() <= limits.max_speed)) fail(fmt::format("speed {} m/s > max_speed = {} m/s", c.dp.norm(), limits.max_speed));
  if (!(c.ddp.norm() <= limits.max_accel)) {
    fail(fmt::format("acceleration {} m/s^2 > max_accel = {} m/s^2", c.ddp.norm(), limits.max_accel));
  }
}

}  // namespace

void check_path(const Path& path, const PathLimits& limits, int samples) {
  const double lap = path.lap_time();
  for (int i = 0; i < samples; ++i) check_sample(path, limits, lap * static_cast<double>(i) / static_cast<double>(samples));
  const std::vector<double> starts = path.segment_starts();
  for (std::size_t k = 0; k < starts.size(); ++k) {
    const double from = starts[k], to = k + 1 < starts.size() ? starts[k + 1] : lap;
    for (int i = 0; i < kSegmentSamples; ++i) {
      const double t = from + (to - from) * static_cast<double>(i) / static_cast<double>(kSegmentSamples);
      if (t < lap) check_sample(path, limits, t);
    }
    // The rest-to-rest quintic's acceleration peaks (its speed peaks at the midpoint, sampled
    // above), so the check is exact on every `stop` segment whatever its length.
    for (double s : {kRestToRestAccelPeak, 1.0 - kRestToRestAccelPeak}) {
      const double t = from + (to - from) * s;
      if (t < lap) check_sample(path, limits, t);
    }
  }
}

}  // namespace fdcmac
