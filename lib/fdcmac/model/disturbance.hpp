// The external disturbance torque d(t) of DisturbanceParams, a smooth function of time so RK4
// integrates it at full order:
//   constant:  d = torque
//   sinusoid:  d_j = A_j sin(2π f t + φ_j)
//   random:    d_j = σ_j √(2/N) Σ_k sin(2π f_jk t + φ_jk), N = components,
//              f_jk uniform in (0, bandwidth], φ_jk uniform in [0, 2π), from the seed.
// The random torque is band-limited by construction and its time-averaged variance is σ_j²
// (each term contributes ½·2/N). Same seed → the same d(t) on every platform.
//
// Cost: the random torque is evaluated without a sine per component. Each component keeps its
// phasor (sin θ_k, cos θ_k) at the last time asked, θ_k = 2π f_k t + φ_k, and is advanced to the
// next time t' by rotation, (s, c) ← (s cos α + c sin α, c cos α − s sin α), α = 2π f_k (t' − t),
// built from the stored rotation of the last step h (RK4 asks at steps of dt/2) and the
// first-order rotation of the rounding remainder t' − t − h (its angle is < 1e-8 rad, where
// sin x = x and cos x = 1 in double precision). Every kReanchorEvery rotations, and whenever
// t' − t is neither ≈ h nor ≈ 0, the phasors are recomputed from the definition, which bounds
// the rotations' rounding drift to ~kReanchorEvery ulp of the sum; at a re-anchoring time d(t)
// is the direct sum bit for bit.
//
// One class for every arm model's vector type (DisturbanceT<Vec2> on the two-link arm,
// DisturbanceT<VecX> with one entry per joint on a chain; model/disturbance.cpp instantiates
// both). The random torque draws joint by joint from one seed, so the first two joints of a chain
// get the two-link arm's frequencies and phases. A random torque of zero deviation on every joint
// is exactly zero (σ_j √(2/N) Σ would be ±0, its sign the seed's): it adds nothing, so a run with
// it does not depend on the disturbance's seed (experiment/batch.hpp runs such replicates once).
// The random torques of one realisation in a process share their evaluations
// (model/disturbance_tape.hpp): a run that asks the times another asked replays its sums.
#pragma once

#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "fdcmac/model/disturbance_tape.hpp"
#include "fdcmac/model/plant_options.hpp"

namespace fdcmac {

template <class Vec>
class DisturbanceT {
 public:
  explicit DisturbanceT(const DisturbanceParamsT<Vec>& params);  // throws std::invalid_argument

  // d(t). The random torque remembers its last two evaluations: an RK4 step asks for t + dt/2
  // twice and the recorder asks for the step's t again, so each costs one evaluation. A time
  // within 4 ε |t| of a remembered one is that time (RK4's t + dt is the next step's (k + 1)·dt
  // but for its last bits; the phase moves by at most ω 4 ε |t|, 7e-12 rad at 2 Hz and 600 s, the
  // size of the rounding of θ itself there): two evaluations a step.
  // Any order of times is allowed; a far or backward jump costs one direct evaluation.
  Vec operator()(double t) const;
  // tau += d(t), the same sums, allocating nothing once the memo is sized (the plant's RK4 stages
  // on a chain).
  void add_to(double t, Vec& tau) const;
  bool enabled() const { return params_.enabled(); }

  // The random torque's components (frequency Hz, phase rad) of joint j, for tests.
  const std::vector<double>& frequencies(int joint) const { return freq_[joint]; }
  const std::vector<double>& phases(int joint) const { return phase_[joint]; }

  // Rotations between two direct evaluations of the random torque's phasors.
  static constexpr int kReanchorEvery = 256;

 private:
  void sum_of_sinusoids(double t, Vec& sum) const;  // the random torque at t, into `sum`
  void unscaled_sum(double t, Vec& sum) const;      // Σ_k sin θ_jk(t) per joint, from the phasors
  void catch_up() const;  // leaves the tape: computes its times so far from fresh phasors
  void set_phasors(double t) const;           // direct: sin, cos of every θ_k(t)
  void set_step_rotation(double h) const;     // cos, sin of 2π f_k h
  void rotate_phasors(int steps, double eps, Vec& sum) const;  // sum ← Σ_k sin θ_k per joint
  int joints() const { return static_cast<int>(freq_.size()); }

  using PerJoint = std::vector<std::vector<double>>;  // [joint][component]
  DisturbanceParamsT<Vec> params_;
  PerJoint freq_, phase_;
  PerJoint omega_;                                   // 2π f_k, rad/s
  double omega_max_ = 0.0;                           // max_k 2π f_k, rad/s
  // Phasor state at time phasor_t_ (NaN: none yet), and the rotation by step_h_.
  mutable PerJoint sin_, cos_, step_cos_, step_sin_;
  mutable double phasor_t_ = std::numeric_limits<double>::quiet_NaN();
  mutable double step_h_ = std::numeric_limits<double>::quiet_NaN();
  mutable int rotations_ = 0;
  mutable double memo_t_[2] = {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN()};
  mutable Vec memo_d_[2];
  mutable int memo_next_ = 0;
  bool silent_ = false;  // random with σ_j = 0 for every j: d(t) = 0, nothing summed
  // The shared evaluations: the tape replayed up to cursor_, or the one recorded (published when
  // the recording torque is destroyed or assigned; a copy records nothing).
  mutable TapeRecorder recorder_;
  mutable std::shared_ptr<const RandomTape> replay_;
  mutable std::size_t cursor_ = 0;
};

using Disturbance = DisturbanceT<Vec2>;
extern template class DisturbanceT<Vec2>;
extern template class DisturbanceT<VecX>;

}  // namespace fdcmac
