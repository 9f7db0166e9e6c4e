// PeriodicSpline (lib/fdcmac/task/periodic_spline.hpp).
#include "fdcmac/task/periodic_spline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace fdcmac {

namespace {

// Thomas algorithm for a tridiagonal system: a sub-, b main, c super-diagonal (a[0], c[n−1]
// unused). Diagonally dominant here, so no pivoting is needed.
std::vector<double> solve_tridiagonal(const std::vector<double>& a, std::vector<double> b, const std::vector<double>& c,
                                      std::vector<double> r) {
  const std::size_t n = b.size();
  for (std::size_t i = 1; i < n; ++i) {
    const double w = a[i] / b[i - 1];
    b[i] -= w * c[i - 1];
    r[i] -= w * r[i - 1];
  }
  std::vector<double> x(n);
  x[n - 1] = r[n - 1] / b[n - 1];
  for (std::size_t i = n - 1; i-- > 0;) x[i] = (r[i] - c[i] * x[i + 1]) / b[i];
  return x;
}

// The cyclic system (corner terms alpha = A[n−1][0], beta = A[0][n−1]) by Sherman–Morrison
// (Numerical Recipes §2.7): solve A' x = r and A' z = u with A' = A − u vᵀ.
std::vector<double> solve_cyclic(const std::vector<double>& a, const std::vector<double>& b, const std::vector<double>& c,
                                 double alpha, double beta, const std::vector<double>& r) {
  const std::size_t n = b.size();
  const double gamma = -b[0];
  std::vector<double> bb = b;
  bb[0] = b[0] - gamma;
  bb[n - 1] = b[n - 1] - alpha * beta / gamma;
  const std::vector<double> x = solve_tridiagonal(a, bb, c, r);
  std::vector<double> u(n, 0.0);
  u[0] = gamma;
  u[n - 1] = alpha;
  const std::vector<double> z = solve_tridiagonal(a, bb, c, u);
  const double fact = (x[0] + beta * x[n - 1] / gamma) / (1.0 + z[0] + beta * z[n - 1] / gamma);
  std::vector<double> out(n);
  for (std::size_t i = 0; i < n; ++i) out[i] = x[i] - fact * z[i];
  return out;
}

}  // namespace

PeriodicSpline::PeriodicSpline(std::vector<double> t, std::vector<double> y, double period, std::vector<double> dy,
                               std::vector<double> ddy)
    : t_(std::move(t)), y_(std::move(y)), dy_(std::move(dy)), ddy_(std::move(ddy)), period_(period), hermite_(!dy_.empty()) {
  const std::size_t n = t_.size();
  if (n < 3) throw std::invalid_argument(fmt::format("PeriodicSpline: expected at least 3 samples, got {}", n));
  if (y_.size() != n || (hermite_ && (dy_.size() != n || ddy_.size() != n)) || (!hermite_ && !ddy_.empty())) {
    throw std::invalid_argument("PeriodicSpline: expected as many values (and first and second derivatives, or none) as times");
  }
  if (!std::isfinite(period) || !(period > 0.0)) {
    throw std::invalid_argument(fmt::format("PeriodicSpline: the period must be finite and > 0, got {}", period));
  }
  for (std::size_t i = 0; i < n; ++i) {
    const double next = i + 1 < n ? t_[i + 1] : t_[0] + period;
    if (!(next > t_[i])) {
      throw std::invalid_argument(fmt::format("PeriodicSpline: sample {} at t = {} is not before the next at t = {}", i + 1, t_[i], next));
    }
  }
  if (hermite_) return;
  // h_i = t_{i+1} − t_i (cyclic); row i couples M_{i−1}, M_i, M_{i+1}.
  std::vector<double> h(n), a(n), b(n), c(n), r(n);
  for (std::size_t i = 0; i < n; ++i) h[i] = (i + 1 < n ? t_[i + 1] : t_[0] + period) - t_[i];
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t prev = (i + n - 1) % n;
    const std::size_t next = (i + 1) % n;
    a[i] = h[prev];
    b[i] = 2.0 * (h[prev] + h[i]);
    c[i] = h[i];
    r[i] = 6.0 * ((y_[next] - y_[i]) / h[i] - (y_[i] - y_[prev]) / h[prev]);
  }
  m_ = solve_cyclic(a, b, c, /*alpha=*/h[n - 1], /*beta=*/h[n - 1], r);
}

ScalarReference PeriodicSpline::at(double t) const {
  const std::size_t n = t_.size();
  // t reduced to [t_0, t_0 + T).
  double tt = std::fmod(t - t_[0], period_);
  if (tt < 0.0) tt += period_;
  tt += t_[0];
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), tt) - t_.begin()) - 1;
  const std::size_t j = (i + 1) % n;
  const double h = (i + 1 < n ? t_[i + 1] : t_[0] + period_) - t_[i];
  if (hermite_) {
    // p(u) = Σ c_k u^k, u = (t − t_i)/h, matching p, h·ṗ, h²·p̈ at u = 0 and 1.
    const double d = y_[j] - y_[i];
    const double v0 = h * dy_[i], v1 = h * dy_[j];
    const double a0 = h * h * ddy_[i], a1 = h * h * ddy_[j];
    const double c0 = y_[i], c1 = v0, c2 = 0.5 * a0;
    const double c3 = 10.0 * d - 6.0 * v0 - 4.0 * v1 - 0.5 * (3.0 * a0 - a1);
    const double c4 = -15.0 * d + 8.0 * v0 + 7.0 * v1 + 0.5 * (3.0 * a0 - 2.0 * a1);
    const double c5 = 6.0 * d - 3.0 * v0 - 3.0 * v1 - 0.5 * (a0 - a1);
    const double u = (tt - t_[i]) / h;
    const double p = c0 + u * (c1 + u * (c2 + u * (c3 + u * (c4 + u * c5))));
    const double dp = c1 + u * (2.0 * c2 + u * (3.0 * c3 + u * (4.0 * c4 + u * 5.0 * c5)));
    const double ddp = 2.0 * c2 + u * (6.0 * c3 + u * (12.0 * c4 + u * 20.0 * c5));
    return ScalarReference{p, dp / h, ddp / (h * h)};
  }
  const double big_a = (t_[i] + h - tt) / h;
  const double big_b = 1.0 - big_a;
  const double mi = m_[i], mj = m_[j];
  ScalarReference r;
  r.s = big_a * y_[i] + big_b * y_[j] + ((big_a * big_a * big_a - big_a) * mi + (big_b * big_b * big_b - big_b) * mj) * h * h / 6.0;
  r.ds = (y_[j] - y_[i]) / h - (3.0 * big_a * big_a - 1.0) / 6.0 * h * mi + (3.0 * big_b * big_b - 1.0) / 6.0 * h * mj;
  r.dds = big_a * mi + big_b * mj;
  return r;
}

}  // namespace fdcmac
