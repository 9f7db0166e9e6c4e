#include "fdcmac/model/disturbance.hpp"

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
    }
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

Vec2 Disturbance::sum_of_sinusoids(double t) const {
  const double scale = std::sqrt(2.0 / params_.components);
  Vec2 d = Vec2::Zero();
  for (int j = 0; j < 2; ++j) {
    double sum = 0.0;
    for (std::size_t k = 0; k < freq_[j].size(); ++k) sum += std::sin(2.0 * kPi * freq_[j][k] * t + phase_[j][k]);
    d(j) = params_.std_dev(j) * scale * sum;
  }
  return d;
}

}  // namespace fdcmac
