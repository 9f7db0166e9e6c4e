#include "fdcmac/sim/lap_reference.hpp"

namespace fdcmac {

LapReference::LapReference(const Path& task, double dt, std::int64_t lap_steps) : task_(task), dt_(dt) {
  if (lap_steps > kMaxTabulatedSteps) return;
  joint_.resize(static_cast<std::size_t>(lap_steps));
  cart_.resize(static_cast<std::size_t>(lap_steps));
  for (std::int64_t k = 0; k < lap_steps; ++k) {
    const double t = static_cast<double>(k) * dt;
    joint_[static_cast<std::size_t>(k)] = task.joint(t);
    cart_[static_cast<std::size_t>(k)] = task.cartesian(t);
  }
}

}  // namespace fdcmac
