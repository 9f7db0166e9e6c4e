#include "fdcmac/model/disturbance.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "fdcmac/model/gaussian_noise.hpp"

namespace fdcmac {

const char* to_string(DisturbanceParams::Type type) {
  switch (type) {
    case DisturbanceParams::Type::none: return "none";
    case DisturbanceParams::Type::constant: return "constant";
    case DisturbanceParams::Type::sinusoid: return "sinusoid";
    case DisturbanceParams::Type::random: return "random";
  }
  return "?";
}

Disturbance::Disturbance(const DisturbanceParams& params) : params_(params) {
  if (params.type != DisturbanceParams::Type::random) return;
  if (!(params.bandwidth > 0.0) || !std::isfinite(params.bandwidth)) {
    throw std::invalid_argument("Disturbance: bandwidth must be finite and > 0");
  }
  if (params.components < 1) throw std::invalid_argument("Disturbance: components must be >= 1");
  GaussianNoise draw(params.seed);
  for (int j = 0; j < 2; ++j) {
    for (int k = 0; k < params.components; ++k) {
      freq_[j].push_back(params.bandwidth * (1.0 - draw.uniform()));  // (0, bandwidth]
      phase_[j].push_back(2.0 * kPi * draw.uniform());
      omega_[j].push_back(2.0 * kPi * freq_[j].back());
      omega_max_ = std::max(omega_max_, omega_[j].back());
    }
    for (auto* v : {&sin_[j], &cos_[j], &step_cos_[j], &step_sin_[j]}) v->assign(freq_[j].size(), 0.0);
  }
}

Vec2 Disturbance::operator()(double t) const {
  switch (params_.type) {
    case DisturbanceParams::Type::none:
      return Vec2::Zero();
    case DisturbanceParams::Type::constant:
      return params_.torque;
    case DisturbanceParams::Type::sinusoid: {
      const double w = 2.0 * kPi * params_.frequency * t;
      return Vec2(params_.amplitude(0) * std::sin(w + params_.phase(0)),
                  params_.amplitude(1) * std::sin(w + params_.phase(1)));
    }
    case DisturbanceParams::Type::random: {
      for (int i = 0; i < 2; ++i) {
        if (memo_t_[i] == t) return memo_d_[i];
      }
      const Vec2 d = sum_of_sinusoids(t);
      memo_t_[memo_next_] = t;
      memo_d_[memo_next_] = d;
      memo_next_ = 1 - memo_next_;
      return d;
    }
  }
  return Vec2::Zero();
}

namespace {

// Below this angle x, sin x = x and cos x = 1 to the last bit (x²/2 < 2⁻⁵⁴, half an ulp of 1).
constexpr double kTinyAngle = 1e-8;

}  // namespace

void Disturbance::set_phasors(double t) const {
  for (int j = 0; j < 2; ++j) {
    for (std::size_t k = 0; k < freq_[j].size(); ++k) {
      const double theta = omega_[j][k] * t + phase_[j][k];  // = 2π f t + φ as the definition reads
      sin_[j][k] = std::sin(theta);
      cos_[j][k] = std::cos(theta);
    }
  }
  rotations_ = 0;
}

void Disturbance::set_step_rotation(double h) const {
  for (int j = 0; j < 2; ++j) {
    for (std::size_t k = 0; k < freq_[j].size(); ++k) {
      step_cos_[j][k] = std::cos(omega_[j][k] * h);
      step_sin_[j][k] = std::sin(omega_[j][k] * h);
    }
  }
  step_h_ = h;
}

// Advances every phasor by (steps·h + eps), steps 0 or 1, |ω eps| < kTinyAngle, and returns the
// sum of the sines per joint. The rotation by ω h + x is (C − x S, S + x C) with (C, S) that of
// ω h, exact to rounding as x² vanishes.
Vec2 Disturbance::rotate_phasors(int steps, double eps) const {
  Vec2 sum;
  for (int j = 0; j < 2; ++j) {
    const std::size_t n = freq_[j].size();
    const double* __restrict omega = omega_[j].data();
    const double* __restrict step_c = step_cos_[j].data();
    const double* __restrict step_s = step_sin_[j].data();
    double* __restrict sn = sin_[j].data();
    double* __restrict cs = cos_[j].data();
    double total = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double x = omega[k] * eps;
      const double rc = steps ? step_c[k] - x * step_s[k] : 1.0;
      const double rs = steps ? step_s[k] + x * step_c[k] : x;
      const double s = sn[k] * rc + cs[k] * rs;
      cs[k] = cs[k] * rc - sn[k] * rs;
      sn[k] = s;
      total += s;
    }
    sum(j) = total;
  }
  ++rotations_;
  return sum;
}

Vec2 Disturbance::sum_of_sinusoids(double t) const {
  const double delta = t - phasor_t_;  // NaN before the first evaluation
  const double tiny = kTinyAngle / omega_max_;
  Vec2 sum;
  if (rotations_ < kReanchorEvery && std::abs(delta - step_h_) < tiny) {
    sum = rotate_phasors(1, delta - step_h_);
  } else if (rotations_ < kReanchorEvery && std::abs(delta) < tiny) {
    sum = rotate_phasors(0, delta);
  } else {
    if (delta > 0.0 && !(std::abs(delta - step_h_) < tiny)) set_step_rotation(delta);
    set_phasors(t);
    for (int j = 0; j < 2; ++j) {
      sum(j) = 0.0;
      for (double s : sin_[j]) sum(j) += s;
    }
  }
  phasor_t_ = t;
  const double scale = std::sqrt(2.0 / params_.components);
  return Vec2(params_.std_dev(0) * scale * sum(0), params_.std_dev(1) * scale * sum(1));
}

}  // namespace fdcmac
