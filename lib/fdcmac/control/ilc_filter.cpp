#include "fdcmac/control/ilc_filter.hpp"

#include <cmath>
#include <complex>
#include <stdexcept>

namespace fdcmac {
namespace {

constexpr double kPi = 3.14159265358979323846;

void moving_average(int m, VecX& x) {
  const Eigen::Index n = x.size();
  const VecX in = x;
  const double w = 1.0 / static_cast<double>(2 * m + 1);
  for (Eigen::Index i = 0; i < n; ++i) {
    double sum = 0.0;
    for (int k = -m; k <= m; ++k) {
      Eigen::Index j = (i + k) % n;
      if (j < 0) j += n;
      sum += in(j);
    }
    x(i) = sum * w;
  }
}

struct Biquad {
  double b0, b1, b2, a1, a2;  // y[i] = b0 x[i] + b1 x[i−1] + b2 x[i−2] − a1 y[i−1] − a2 y[i−2]
};

Biquad butterworth2(double cutoff) {
  const double k = std::tan(kPi * cutoff);
  const double norm = 1.0 / (1.0 + std::sqrt(2.0) * k + k * k);
  const double b0 = k * k * norm;
  return {b0, 2.0 * b0, b0, 2.0 * (k * k - 1.0) * norm, (1.0 - std::sqrt(2.0) * k + k * k) * norm};
}

// Samples after which the filter's transient has decayed below 1e-17 of its start: the largest
// pole modulus r of z² + a1 z + a2, r^L < 1e-17.
Eigen::Index settling_samples(const Biquad& f) {
  const std::complex<double> d = std::sqrt(std::complex<double>(f.a1 * f.a1 - 4.0 * f.a2, 0.0));
  const double r = std::max(std::abs((-f.a1 + d) / 2.0), std::abs((-f.a1 - d) / 2.0));
  if (!(r < 1.0)) throw std::logic_error("apply_q_filter: unstable Butterworth section");
  if (r == 0.0) return 2;
  return static_cast<Eigen::Index>(std::ceil(std::log(1e-17) / std::log(r))) + 2;
}

// One causal pass over the periodic series, in its periodic steady state: the filter runs over
// `warm` samples of the series before the lap (wrapping as often as needed), then over the lap.
void periodic_pass(const Biquad& f, Eigen::Index warm, VecX& x) {
  const Eigen::Index n = x.size();
  const VecX in = x;
  double x1 = 0.0, x2 = 0.0, y1 = 0.0, y2 = 0.0;
  for (Eigen::Index s = -warm; s < n; ++s) {
    Eigen::Index j = s % n;
    if (j < 0) j += n;
    const double xi = in(j);
    const double y = f.b0 * xi + f.b1 * x1 + f.b2 * x2 - f.a1 * y1 - f.a2 * y2;
    x2 = x1;
    x1 = xi;
    y2 = y1;
    y1 = y;
    if (s >= 0) x(s) = y;
  }
}

}  // namespace

void apply_q_filter(const QFilterSpec& q, VecX& x) {
  if (x.size() == 0) return;
  switch (q.kind) {
    case QFilterKind::none:
      return;
    case QFilterKind::moving_average:
      if (q.half_window < 0) throw std::invalid_argument("apply_q_filter: negative half-window");
      moving_average(q.half_window, x);
      return;
    case QFilterKind::butterworth: {
      if (!(q.cutoff > 0.0 && q.cutoff < 0.5)) throw std::invalid_argument("apply_q_filter: cutoff must be in (0, 0.5) cycles per sample");
      const Biquad f = butterworth2(q.cutoff);
      const Eigen::Index warm = settling_samples(f);
      periodic_pass(f, warm, x);  // forward
      x.reverseInPlace();
      periodic_pass(f, warm, x);  // backward: the phase of the forward pass cancels
      x.reverseInPlace();
      return;
    }
  }
}

}  // namespace fdcmac
