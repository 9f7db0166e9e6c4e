// One lap of the exact reference at the plant steps t = k·dt, k = 0 … lap_steps − 1. Every lap
// sees the same values: the reference is periodic and each value is the same pure function of
// k·dt. Up to kMaxTabulatedSteps steps it is tabulated once (a look-up per step); a longer lap
// (a small dt) evaluates it at each step instead, so memory does not grow with the step count
// (at dt = 1 µs a table would take 1.1 GB). Both ways give the same values bit for bit.
#pragma once

#include <cstdint>
#include <vector>

#include "fdcmac/task/path.hpp"

namespace fdcmac {

class LapReference {
 public:
  static constexpr std::int64_t kMaxTabulatedSteps = std::int64_t{1} << 17;  // 12.6 MB of table

  LapReference(const Path& task, double dt, std::int64_t lap_steps);

  bool tabulated() const { return !joint_.empty(); }

  // The reference at step k of the lap; valid until the next call (when not tabulated).
  const JointReference& joint(std::int64_t k) {
    if (tabulated()) return joint_[static_cast<std::size_t>(k)];
    joint_now_ = task_.joint(static_cast<double>(k) * dt_);
    return joint_now_;
  }
  const CartesianReference& cartesian(std::int64_t k) {
    if (tabulated()) return cart_[static_cast<std::size_t>(k)];
    cart_now_ = task_.cartesian(static_cast<double>(k) * dt_);
    return cart_now_;
  }

 private:
  const Path& task_;
  double dt_;
  std::vector<JointReference> joint_;
  std::vector<CartesianReference> cart_;
  JointReference joint_now_{};
  CartesianReference cart_now_{};
};

}  // namespace fdcmac
