// JointTask: per-joint min-jerk cycles and sums of sinusoids (see the header for the law).
#include "fdcmac/task/joint_task.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "fdcmac/task/min_jerk.hpp"

namespace fdcmac {

namespace {

ScalarReference cycle_at(const MinJerkCycle& c, double lap_time, double t) {
  const int k = static_cast<int>(c.points.size());
  const double segment = lap_time / k;
  double in_lap = std::fmod(t, lap_time);
  if (in_lap < 0.0) in_lap += lap_time;
  // floor may round up at a boundary: clamp the segment index.
  const int i = std::min(static_cast<int>(in_lap / segment), k - 1);
  const double move = segment - c.dwell;
  const double tau = (in_lap - i * segment - c.dwell) / move;
  const double from = c.points[static_cast<std::size_t>(i)];
  const double delta = c.points[static_cast<std::size_t>((i + 1) % k)] - from;
  const ScalarReference s = min_jerk(tau);  // clamped: at rest before τ = 0
  return ScalarReference{from + delta * s.s, delta * s.ds / move, delta * s.dds / (move * move)};
}

}  // namespace

JointTask::JointTask(double lap_time, std::vector<JointSignal> joints) : lap_time_(lap_time), joints_(std::move(joints)) {
  if (!std::isfinite(lap_time) || !(lap_time > 0.0)) {
    throw std::invalid_argument(fmt::format("JointTask: lap_time must be finite and > 0, got {}", lap_time));
  }
  if (joints_.empty()) throw std::invalid_argument("JointTask: no joint signal");
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    const auto* c = std::get_if<MinJerkCycle>(&joints_[j]);
    if (!c) continue;
    if (c->points.size() < 2) {
      throw std::invalid_argument(fmt::format("JointTask: joint {} min-jerk cycle needs at least 2 points, got {}", j + 1, c->points.size()));
    }
    const double segment = lap_time / static_cast<double>(c->points.size());
    if (!(c->dwell >= 0.0 && c->dwell < segment)) {
      throw std::invalid_argument(fmt::format("JointTask: joint {} dwell {} s must be in [0, {}) (lap_time / points)", j + 1, c->dwell, segment));
    }
  }
}

ScalarReference JointTask::joint(int i, double t) const {
  const JointSignal& s = joints_.at(static_cast<std::size_t>(i));
  if (const auto* c = std::get_if<MinJerkCycle>(&s)) return cycle_at(*c, lap_time_, t);
  return std::get<SinusoidSum>(s).at(t);
}

JointReferenceT<VecX> JointTask::at(double t) const {
  JointReferenceT<VecX> r;
  const int n = joints();
  r.q.resize(n);
  r.dq.resize(n);
  r.ddq.resize(n);
  for (int i = 0; i < n; ++i) {
    const ScalarReference s = joint(i, t);
    r.q(i) = s.s;
    r.dq(i) = s.ds;
    r.ddq(i) = s.dds;
  }
  return r;
}

}  // namespace fdcmac
