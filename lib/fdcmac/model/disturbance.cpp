#include "fdcmac/model/disturbance.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>

#include "fdcmac/model/gaussian_noise.hpp"
#include "fdcmac/io/target_clones.hpp"

namespace fdcmac {

const char* to_string(DisturbanceType type) {
  switch (type) {
    case DisturbanceType::none: return "none";
    case DisturbanceType::constant: return "constant";
    case DisturbanceType::sinusoid: return "sinusoid";
    case DisturbanceType::random: return "random";
  }
  return "?";
}

template <class Vec>
DisturbanceT<Vec>::DisturbanceT(const DisturbanceParamsT<Vec>& params) : params_(params) {
  memo_d_[0] = memo_d_[1] = params.torque;  // sized per joint
  if (params.type != DisturbanceType::random) return;
  if (!(params.bandwidth > 0.0) || !std::isfinite(params.bandwidth)) {
    throw std::invalid_argument("Disturbance: bandwidth must be finite and > 0");
  }
  if (params.components < 1) throw std::invalid_argument("Disturbance: components must be >= 1");
  silent_ = params.std_dev.isZero(0.0);
  GaussianNoise draw(params.seed);
  const std::size_t n = static_cast<std::size_t>(params.std_dev.size());
  for (PerJoint* v : {&freq_, &phase_, &omega_, &sin_, &cos_, &step_cos_, &step_sin_}) v->resize(n);
  for (std::size_t j = 0; j < n; ++j) {
    for (int k = 0; k < params.components; ++k) {
      freq_[j].push_back(params.bandwidth * (1.0 - draw.uniform()));  // (0, bandwidth]
      phase_[j].push_back(2.0 * kPi * draw.uniform());
      omega_[j].push_back(2.0 * kPi * freq_[j].back());
      omega_max_ = std::max(omega_max_, omega_[j].back());
    }
    for (auto* v : {&sin_[j], &cos_[j], &step_cos_[j], &step_sin_[j]}) v->assign(freq_[j].size(), 0.0);
  }
  if (silent_) return;
  recorder_.key = disturbance_tape_key(params.seed, params.bandwidth, params.components, static_cast<int>(n));
  RandomTapeUse use = use_random_tape(recorder_.key);
  replay_ = std::move(use.replay);
  recorder_.tape = std::move(use.record);
}

namespace {

// Below this angle x, sin x = x and cos x = 1 to the last bit (x²/2 < 2⁻⁵⁴, half an ulp of 1).
constexpr double kTinyAngle = 1e-8;

// One time to the rounding of its computation: RK4's t + dt and the next step's (k + 1)·dt
// differ by up to 2 ulp of t. |a − b| ≤ 4 ε |b| (NaN, a memo not yet set: false).
bool same_time(double a, double b) { return std::abs(a - b) <= 4.0 * std::numeric_limits<double>::epsilon() * std::abs(b); }

// Σ x_k in four interleaved partial sums, ((Σ x_4i + Σ x_4i+1) + (Σ x_4i+2 + Σ x_4i+3)): one
// vector addition per four components, where the sum in component order is a chain of n
// dependent additions. The direct evaluation and the rotation sum alike (inlined into
// rotate_joint's clones, so the AVX2 one adds four at once).
[[gnu::always_inline]] inline double sum_of(std::size_t n, const double* x) {
  double a[4] = {0.0, 0.0, 0.0, 0.0};
  std::size_t k = 0;
  for (; k + 4 <= n; k += 4) {
    for (int l = 0; l < 4; ++l) a[l] += x[k + l];
  }
  for (int l = 0; k < n; ++k, ++l) a[l] += x[k];
  return (a[0] + a[1]) + (a[2] + a[3]);
}

}  // namespace

template <class Vec>
Vec DisturbanceT<Vec>::operator()(double t) const {
  switch (params_.type) {
    case DisturbanceType::none:
      return Vec::Zero(params_.torque.size());
    case DisturbanceType::constant:
      return params_.torque;
    case DisturbanceType::sinusoid: {
      const double w = 2.0 * kPi * params_.frequency * t;
      Vec d(params_.amplitude.size());
      for (Eigen::Index j = 0; j < d.size(); ++j) d(j) = params_.amplitude(j) * std::sin(w + params_.phase(j));
      return d;
    }
    case DisturbanceType::random: {
      if (silent_) return Vec::Zero(params_.std_dev.size());
      for (int i = 0; i < 2; ++i) {
        if (same_time(memo_t_[i], t)) return memo_d_[i];
      }
      Vec d;
      sum_of_sinusoids(t, d);
      memo_t_[memo_next_] = t;
      memo_d_[memo_next_] = d;
      memo_next_ = 1 - memo_next_;
      return d;
    }
  }
  return Vec::Zero(params_.torque.size());
}

template <class Vec>
void DisturbanceT<Vec>::add_to(double t, Vec& tau) const {
  switch (params_.type) {
    case DisturbanceType::none:
      return;
    case DisturbanceType::constant:
      tau += params_.torque;
      return;
    case DisturbanceType::sinusoid: {
      const double w = 2.0 * kPi * params_.frequency * t;
      for (Eigen::Index j = 0; j < tau.size(); ++j) tau(j) += params_.amplitude(j) * std::sin(w + params_.phase(j));
      return;
    }
    case DisturbanceType::random: {
      if (silent_) return;
      for (int i = 0; i < 2; ++i) {
        if (same_time(memo_t_[i], t)) {
          tau += memo_d_[i];
          return;
        }
      }
      Vec& d = memo_d_[memo_next_];
      sum_of_sinusoids(t, d);
      memo_t_[memo_next_] = t;
      memo_next_ = 1 - memo_next_;
      tau += d;
      return;
    }
  }
}


template <class Vec>
void DisturbanceT<Vec>::set_phasors(double t) const {
  for (std::size_t j = 0; j < freq_.size(); ++j) {
    for (std::size_t k = 0; k < freq_[j].size(); ++k) {
      const double theta = omega_[j][k] * t + phase_[j][k];  // = 2π f t + φ as the definition reads
      sin_[j][k] = std::sin(theta);
      cos_[j][k] = std::cos(theta);
    }
  }
  rotations_ = 0;
}

template <class Vec>
void DisturbanceT<Vec>::set_step_rotation(double h) const {
  for (std::size_t j = 0; j < freq_.size(); ++j) {
    for (std::size_t k = 0; k < freq_[j].size(); ++k) {
      step_cos_[j][k] = std::cos(omega_[j][k] * h);
      step_sin_[j][k] = std::sin(omega_[j][k] * h);
    }
  }
  step_h_ = h;
}

namespace {

// Advances every phasor (sn, cs) of one joint by ω h + ω eps (step; eps = 0: the stored rotation
// alone) or by ω eps (no step), |ω eps| < kTinyAngle, and returns the sum of the sines. The rotation by ω h + x is
// (C − x S, S + x C) with (C, S) that of ω h, exact to rounding as x² vanishes. The rotation runs
// apart from the sum, so it vectorises; the sum is the direct evaluation's (sum_of).
FDCMAC_TARGET_CLONES double rotate_joint(std::size_t n, const double* __restrict omega, const double* __restrict step_c,
                                         const double* __restrict step_s, double* __restrict sn, double* __restrict cs,
                                         bool step, double eps) {
  if (step && eps == 0.0) {
    for (std::size_t k = 0; k < n; ++k) {
      const double s = sn[k] * step_c[k] + cs[k] * step_s[k];
      cs[k] = cs[k] * step_c[k] - sn[k] * step_s[k];
      sn[k] = s;
    }
  } else if (step) {
    for (std::size_t k = 0; k < n; ++k) {
      const double x = omega[k] * eps;
      const double rc = step_c[k] - x * step_s[k];
      const double rs = step_s[k] + x * step_c[k];
      const double s = sn[k] * rc + cs[k] * rs;
      cs[k] = cs[k] * rc - sn[k] * rs;
      sn[k] = s;
    }
  } else {
    for (std::size_t k = 0; k < n; ++k) {
      const double x = omega[k] * eps;  // the rotation (1, x): s·1 + c·x, c·1 − s·x
      const double s = sn[k] + cs[k] * x;
      cs[k] = cs[k] - sn[k] * x;
      sn[k] = s;
    }
  }
  return sum_of(n, sn);
}

}  // namespace

template <class Vec>
void DisturbanceT<Vec>::rotate_phasors(int steps, double eps, Vec& sum) const {
  for (int j = 0; j < joints(); ++j) {
    sum(j) = rotate_joint(freq_[j].size(), omega_[j].data(), step_cos_[j].data(), step_sin_[j].data(), sin_[j].data(),
                          cos_[j].data(), steps != 0, eps);
  }
  ++rotations_;
}

template <class Vec>
void DisturbanceT<Vec>::sum_of_sinusoids(double t, Vec& sum) const {
  sum.resize(joints());
  const int n = joints();
  if (replay_ && cursor_ < replay_->t.size() && replay_->t[cursor_] == t) {
    const double* recorded = replay_->values.data() + cursor_ * static_cast<std::size_t>(n);
    for (int j = 0; j < n; ++j) sum(j) = recorded[j];
    ++cursor_;
  } else {
    if (replay_) catch_up();
    unscaled_sum(t, sum);
    if (recorder_.tape) {
      recorder_.tape->t.push_back(t);
      for (int j = 0; j < n; ++j) recorder_.tape->values.push_back(sum(j));
    }
  }
  const double scale = std::sqrt(2.0 / params_.components);
  for (int j = 0; j < n; ++j) sum(j) = params_.std_dev(j) * scale * sum(j);
}

template <class Vec>
void DisturbanceT<Vec>::catch_up() const {
  const std::shared_ptr<const RandomTape> tape = std::move(replay_);
  replay_.reset();
  phasor_t_ = step_h_ = std::numeric_limits<double>::quiet_NaN();
  rotations_ = 0;
  Vec scratch;
  scratch.resize(joints());
  for (std::size_t i = 0; i < cursor_; ++i) unscaled_sum(tape->t[i], scratch);
}

template <class Vec>
void DisturbanceT<Vec>::unscaled_sum(double t, Vec& sum) const {
  const double delta = t - phasor_t_;  // NaN before the first evaluation
  const double tiny = kTinyAngle / omega_max_;
  if (rotations_ < kReanchorEvery && std::abs(delta - step_h_) < tiny) {
    // t one step on but for the rounding of the times (same_time): the rotation by the step.
    rotate_phasors(1, same_time(phasor_t_ + step_h_, t) ? 0.0 : delta - step_h_, sum);
  } else if (rotations_ < kReanchorEvery && std::abs(delta) < tiny) {
    rotate_phasors(0, delta, sum);
  } else {
    if (delta > 0.0 && !(std::abs(delta - step_h_) < tiny)) set_step_rotation(delta);
    set_phasors(t);
    for (int j = 0; j < joints(); ++j) sum(j) = sum_of(sin_[j].size(), sin_[j].data());
  }
  phasor_t_ = t;
}

template class DisturbanceT<Vec2>;
template class DisturbanceT<VecX>;

}  // namespace fdcmac
