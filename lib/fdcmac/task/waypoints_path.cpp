// WaypointsPath (lib/fdcmac/task/waypoints_path.hpp).
#include "fdcmac/task/waypoints_path.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <Eigen/LU>
#include <fmt/format.h>

#include "fdcmac/task/min_jerk.hpp"

namespace fdcmac {

namespace {

// The periodic minimum-jerk spline's quintics (header: the C³ and C⁴ rows at each knot i, with
// m = i − 1 and k = i + 1 mod n, the unknowns ordered v_0, a_0, v_1, a_1, …).
std::vector<std::array<Vec2, 6>> spline_quintics(const std::vector<Vec2>& points, const std::vector<double>& times,
                                                 double period) {
  const std::size_t n = points.size();
  auto duration = [&](std::size_t i) { return (i + 1 < n ? times[i + 1] : period) - times[i]; };
  auto span = [&](std::size_t i) -> Vec2 { return points[(i + 1) % n] - points[i]; };
  const Eigen::Index size = static_cast<Eigen::Index>(2 * n);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(size, size);
  Eigen::MatrixXd rhs(size, 2);
  auto v_col = [](std::size_t j) { return static_cast<Eigen::Index>(2 * j); };
  auto a_col = [](std::size_t j) { return static_cast<Eigen::Index>(2 * j + 1); };
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t m = (i + n - 1) % n;
    const std::size_t k = (i + 1) % n;
    const double hb = duration(m);  // Δ_{i−1}, the segment ending at knot i
    const double ha = duration(i);  // Δ_i, the segment starting there
    const Vec2 db = span(m);
    const Vec2 da = span(i);
    const Eigen::Index jerk = static_cast<Eigen::Index>(2 * i);
    const Eigen::Index snap = jerk + 1;
    // j_{i−1}(Δ_{i−1}) − j_i(0) = 0
    a(jerk, v_col(m)) += -24.0 / (hb * hb);
    a(jerk, v_col(i)) += -36.0 / (hb * hb) + 36.0 / (ha * ha);
    a(jerk, v_col(k)) += 24.0 / (ha * ha);
    a(jerk, a_col(m)) += -3.0 / hb;
    a(jerk, a_col(i)) += 9.0 / hb + 9.0 / ha;
    a(jerk, a_col(k)) += -3.0 / ha;
    rhs.row(jerk) = (60.0 * da / (ha * ha * ha) - 60.0 * db / (hb * hb * hb)).transpose();
    // s_{i−1}(Δ_{i−1}) − s_i(0) = 0
    a(snap, v_col(m)) += -168.0 / (hb * hb * hb);
    a(snap, v_col(i)) += -192.0 / (hb * hb * hb) - 192.0 / (ha * ha * ha);
    a(snap, v_col(k)) += -168.0 / (ha * ha * ha);
    a(snap, a_col(m)) += -24.0 / (hb * hb);
    a(snap, a_col(i)) += 36.0 / (hb * hb) - 36.0 / (ha * ha);
    a(snap, a_col(k)) += 24.0 / (ha * ha);
    rhs.row(snap) = (-360.0 * da / (ha * ha * ha * ha) - 360.0 * db / (hb * hb * hb * hb)).transpose();
  }
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(a);
  if (lu.rank() < size) throw std::invalid_argument("WaypointsPath: the spline's knot equations are singular");
  const Eigen::MatrixXd x = lu.solve(rhs);
  std::vector<std::array<Vec2, 6>> out(n);
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t k = (i + 1) % n;
    const double h = duration(i);
    const Vec2 d = span(i);
    const Vec2 v0 = x.row(v_col(i)).transpose(), a0 = x.row(a_col(i)).transpose();
    const Vec2 v1 = x.row(v_col(k)).transpose(), a1 = x.row(a_col(k)).transpose();
    out[i] = {points[i],
              v0,
              0.5 * a0,
              (20.0 * d - (12.0 * v0 + 8.0 * v1) * h - (3.0 * a0 - a1) * h * h) / (2.0 * std::pow(h, 3)),
              (-30.0 * d + (16.0 * v0 + 14.0 * v1) * h + (3.0 * a0 - 2.0 * a1) * h * h) / (2.0 * std::pow(h, 4)),
              (12.0 * d - 6.0 * (v0 + v1) * h - (a0 - a1) * h * h) / (2.0 * std::pow(h, 5))};
  }
  return out;
}

}  // namespace

std::vector<double> equal_times(std::size_t n, double period) {
  std::vector<double> t(n);
  for (std::size_t i = 0; i < n; ++i) t[i] = period * static_cast<double>(i) / static_cast<double>(n);
  return t;
}

WaypointsPath::WaypointsPath(const WaypointsParams& params)
    : CartesianPath(params.period, "WaypointsPath"), params_(params) {
  const std::size_t n = params.points.size();
  if (n < 3) throw std::invalid_argument(fmt::format("WaypointsPath: expected at least 3 points, got {}", n));
  if (params.profile == WaypointsProfile::spline && n > kMaxSplinePoints) {
    throw std::invalid_argument(fmt::format("WaypointsPath: the spline profile takes at most {} points, got {}",
                                            kMaxSplinePoints, n));
  }
  if (params.times.size() != n) {
    throw std::invalid_argument(fmt::format("WaypointsPath: expected one time per point ({}), got {}", n, params.times.size()));
  }
  if (params.times[0] != 0.0) {
    throw std::invalid_argument(fmt::format("WaypointsPath: the first point's time must be 0, got {}", params.times[0]));
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!params.points[i].allFinite()) throw std::invalid_argument(fmt::format("WaypointsPath: point {} is not finite", i + 1));
    const double next = i + 1 < n ? params.times[i + 1] : params.period;
    if (!(next > params.times[i])) {
      throw std::invalid_argument(fmt::format("WaypointsPath: times must increase and stay below the period {} s: "
                                              "point {} at {} s, then {} s",
                                              params.period, i + 1, params.times[i], next));
    }
  }
  if (params.profile == WaypointsProfile::spline) quintics_ = spline_quintics(params.points, params.times, params.period);
}

Vec2 WaypointsPath::segment_derivative(std::size_t i, double tau, int k) const {
  if (quintics_.empty() || i >= quintics_.size() || k < 0 || k > 5) {
    throw std::invalid_argument(fmt::format("WaypointsPath: no spline segment {} or derivative order {}", i, k));
  }
  // d^k/dτ^k Σ_j c_j τ^j = Σ_{j≥k} c_j j!/(j−k)! τ^{j−k}, by Horner from the top.
  Vec2 sum = Vec2::Zero();
  for (int j = 5; j >= k; --j) {
    double falling = 1.0;
    for (int r = 0; r < k; ++r) falling *= j - r;
    sum = sum * tau + falling * quintics_[i][static_cast<std::size_t>(j)];
  }
  return sum;
}

CartesianReference WaypointsPath::at_lap_time(double tl) const {
  const std::vector<double>& t = params_.times;
  const std::size_t n = t.size();
  // The segment whose start is the last time ≤ tl.
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), tl) - t.begin()) - 1;
  const double start = t[i];
  if (params_.profile == WaypointsProfile::spline) {
    const double tau = tl - start;
    return CartesianReference{segment_derivative(i, tau, 0), segment_derivative(i, tau, 1), segment_derivative(i, tau, 2)};
  }
  const double duration = (i + 1 < n ? t[i + 1] : params_.period) - start;
  const Vec2 from = params_.points[i];
  const Vec2 span = params_.points[(i + 1) % n] - from;
  const ScalarReference m = min_jerk((tl - start) / duration);
  return CartesianReference{from + m.s * span, (m.ds / duration) * span, (m.dds / (duration * duration)) * span};
}

}  // namespace fdcmac
