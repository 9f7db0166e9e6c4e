// The external disturbance torque d(t) of DisturbanceParams, a smooth function of time so RK4
// integrates it at full order:
//   constant:  d = torque
//   sinusoid:  d_j = A_j sin(2π f t + φ_j)
//   random:    d_j = σ_j √(2/N) Σ_k sin(2π f_jk t + φ_jk), N = components,
//              f_jk uniform in (0, bandwidth], φ_jk uniform in [0, 2π), from the seed.
// The random torque is band-limited by construction and its time-averaged variance is σ_j²
// (each term contributes ½·2/N). Same seed → the same d(t) on every platform.
#pragma once

#include <limits>
#include <vector>

#include "fdcmac/model/plant_options.hpp"

namespace fdcmac {

class Disturbance {
 public:
  explicit Disturbance(const DisturbanceParams& params);  // throws std::invalid_argument

  // d(t). The random torque remembers its last two evaluations: an RK4 step asks for t + dt/2
  // twice and the recorder asks for the step's t again, so each costs one evaluation.
  Vec2 operator()(double t) const;
  bool enabled() const { return params_.enabled(); }

  // The random torque's components (frequency Hz, phase rad) of joint j, for tests.
  const std::vector<double>& frequencies(int joint) const { return freq_[joint]; }

 private:
  Vec2 sum_of_sinusoids(double t) const;

  DisturbanceParams params_;
  std::vector<double> freq_[2], phase_[2];
  mutable double memo_t_[2] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  mutable Vec2 memo_d_[2];
  mutable int memo_next_ = 0;
};

}  // namespace fdcmac
