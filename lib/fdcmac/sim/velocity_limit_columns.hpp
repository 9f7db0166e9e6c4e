// The joints' speed against the velocity limits of the arm's description (issue 28 item 3), per
// lap in iterations.csv, on an arm whose description gives a velocity limit for at least one
// joint (ArmDynamics::velocity_limits; never on the two-link closed form, so its files keep their
// columns):
//   max_velocity_limit_ratio = max over the lap's plant steps and the limited joints j of
//                              |q̇_j| / limit_j      (unit-free; > 1: a limit was crossed)
//   velocity_over_limit_time_s = the time in the lap during which some |q̇_j| > limit_j
// The limits are reported, not enforced: the plant moves as its dynamics say.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "fdcmac/io/column_sink.hpp"
#include "fdcmac/model/plant.hpp"

namespace fdcmac {

template <class Model>
class VelocityLimitColumnsT {
 public:
  explicit VelocityLimitColumnsT(const PlantT<Model>& plant);

  void start_lap() {
    worst_ratio_ = 0.0;
    over_steps_ = 0;
  }
  // One plant step at joint velocities dq.
  void sample(const ArmVec<Model>& dq) {
    if constexpr (std::is_same_v<Model, Arm>) return;  // no description: nothing on the hot path
    if (!on_) return;
    double ratio = 0.0;
    for (Eigen::Index j = 0; j < inverse_limit_.size(); ++j) ratio = std::max(ratio, std::abs(dq(j)) * inverse_limit_(j));
    worst_ratio_ = std::max(worst_ratio_, ratio);
    if (ratio > 1.0) ++over_steps_;
  }
  // iterations.csv, over a lap of plant steps of `dt` s.
  void lap_columns(ColumnSink& out, double dt) const;

 private:
  bool on_ = false;
  VecX inverse_limit_;  // 1/limit_j, 0 for a joint without one
  double worst_ratio_ = 0.0;
  std::int64_t over_steps_ = 0;
};

extern template class VelocityLimitColumnsT<Arm>;
extern template class VelocityLimitColumnsT<ArmDynamics>;

}  // namespace fdcmac
