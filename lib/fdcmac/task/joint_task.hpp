// JointTask: a joint-space reference for an n-joint arm (issue 15), one signal per joint, exact
// q̇d and q̈d, periodic with the lap time. Each joint follows either
//   - a min-jerk cycle through its points p_0 … p_{k−1} (rad): the lap is k equal segments of
//     T = lap_time / k; in segment i the joint rests at p_i for `dwell` s, then moves to
//     p_{(i+1) mod k} along the quintic (task/min_jerk.hpp) in T_m = T − dwell:
//       qd = p_i + (p_{i+1} − p_i) s(τ),  q̇d = Δp s'(τ)/T_m,  q̈d = Δp s''(τ)/T_m²,  τ = (t_seg − dwell)/T_m
//     C² everywhere (the quintic starts and ends at rest), so the lap repeats smoothly; or
//   - a sum of sinusoids (task/sinusoid_sum.hpp), periodic with the lap when every frequency is
//     a whole multiple of 1/lap_time (checked by the config reader, not here).
#pragma once

#include <variant>
#include <vector>

#include "fdcmac/task/joint_reference.hpp"
#include "fdcmac/task/scalar_reference.hpp"
#include "fdcmac/task/sinusoid_sum.hpp"

namespace fdcmac {

struct MinJerkCycle {
  std::vector<double> points;  // rad, at least 2
  double dwell = 0.0;          // s at rest at each point, < lap_time / points
};

using JointSignal = std::variant<MinJerkCycle, SinusoidSum>;

class JointTask final : public JointReferenceSource {
 public:
  // Throws std::invalid_argument: lap_time not finite and > 0, no joint, a cycle with fewer
  // than 2 points or a dwell not in [0, lap_time / points).
  JointTask(double lap_time, std::vector<JointSignal> joints);

  int joints() const override { return static_cast<int>(joints_.size()); }
  double lap_time() const override { return lap_time_; }

  // The reference at t ≥ 0 (s since the start of the run).
  JointReferenceT<VecX> at(double t) const override;
  // One joint's value and time derivatives at t.
  ScalarReference joint(int i, double t) const;

 private:
  double lap_time_;
  std::vector<JointSignal> joints_;
};

}  // namespace fdcmac
