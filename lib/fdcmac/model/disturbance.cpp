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

// Rotation angles below this use the Taylor series; its first omitted terms, x⁵/120 and x⁶/720,
// are below 1e-22 there, far under one ulp of 1.
constexpr double kSmallAngle = 1e-4;

}  // namespace

void Disturbance::set_phasors(double t) const {
  for (int j = 0; j < 2; ++j) {
    for (std::size_t k = 0; k < freq_[j].size(); ++k) {
      const double theta = omega_[j][k] * t + phase_[j][k];  // = 2π f t + φ as the definition reads
      sin_[j][k] = std::sin(theta);
      cos_[j][k] = std::cos(theta);
    }
  }
  phasor_t_ = t;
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

// Advances every phasor by time dt (by_step: by step_h_ + dt, the stored rotation first).
void Disturbance::rotate_phasors(double dt, bool by_step) const {
  for (int j = 0; j < 2; ++j) {
    for (std::size_t k = 0; k < freq_[j].size(); ++k) {
      double s = sin_[j][k], c = cos_[j][k];
      if (by_step) {
        const double cs = step_cos_[j][k], sn = step_sin_[j][k];
        const double s1 = s * cs + c * sn;
        c = c * cs - s * sn;
        s = s1;
      }
      if (dt != 0.0) {
        const double x = omega_[j][k] * dt, x2 = x * x;
        const double sn = x * (1.0 - x2 / 6.0);             // sin x to x³
        const double cs = 1.0 - x2 / 2.0 * (1.0 - x2 / 12.0);  // cos x to x⁴
        const double s1 = s * cs + c * sn;
        c = c * cs - s * sn;
        s = s1;
      }
      sin_[j][k] = s;
      cos_[j][k] = c;
    }
  }
  ++rotations_;
}

Vec2 Disturbance::sum_of_sinusoids(double t) const {
  const double delta = t - phasor_t_;  // NaN before the first evaluation
  const double small = kSmallAngle / omega_max_;
  if (rotations_ < kReanchorEvery && std::abs(delta - step_h_) <= small) {
    rotate_phasors(delta - step_h_, true);
  } else if (rotations_ < kReanchorEvery && std::abs(delta) <= small) {
    rotate_phasors(delta, false);
  } else {
    if (delta > 0.0 && std::abs(delta - step_h_) > small) set_step_rotation(delta);
    set_phasors(t);
  }
  phasor_t_ = t;
  const double scale = std::sqrt(2.0 / params_.components);
  Vec2 d = Vec2::Zero();
  for (int j = 0; j < 2; ++j) {
    double sum = 0.0;
    for (double s : sin_[j]) sum += s;
    d(j) = params_.std_dev(j) * scale * sum;
  }
  return d;
}

}  // namespace fdcmac
