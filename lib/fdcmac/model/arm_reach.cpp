// arm_reach (lib/fdcmac/model/arm_reach.hpp).
#include "fdcmac/model/arm_reach.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/QR>

namespace fdcmac {
namespace {

constexpr int kIterations = 400;
// IRLS weights 1/√(|r_k|² + ε²), ε shrinking from the start's R by this factor per iteration to
// 1e-12·R: a segment of zero length at the start (two axes that meet) would otherwise take an
// unbounded weight and stay at zero where the optimum needs it longer. The bound is evaluated
// exactly at every iterate, so ε only affects convergence.
constexpr double kShrink = 0.93;

}  // namespace

double arm_reach(const ArmDynamics& arm, const std::vector<double>& travel) {
  const int n = arm.joints();
  const VecX zero = VecX::Zero(n);
  const Eigen::Vector3d p = arm.tool_pose(zero).translation();
  const MatX J = arm.jacobian(zero);
  std::vector<Eigen::Vector3d> a, w;  // the revolute joints' axes: a point and the unit direction
  double slides = 0.0;                // Σ s_i of the prismatic joints
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();  // the base origin, to pick f_1
  std::vector<double> t;  // the start: each f_i the point of its axis nearest f_{i−1}
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d wi = J.block<3, 1>(3, i);
    if (wi.norm() == 0.0) {  // prismatic
      const double s = static_cast<std::size_t>(i) < travel.size() ? travel[static_cast<std::size_t>(i)]
                                                                   : std::numeric_limits<double>::infinity();
      if (!(s >= 0.0) || std::isinf(s)) return std::numeric_limits<double>::infinity();
      slides += s;
      continue;
    }
    // A unit axis for a revolute joint; 1e-9 only tells it from a joint that is neither.
    if (!(std::abs(wi.norm() - 1.0) <= 1e-9)) return std::numeric_limits<double>::infinity();
    const Eigen::Vector3d on_axis = p + wi.cross(J.block<3, 1>(0, i));
    t.push_back(wi.dot(previous - on_axis));
    a.push_back(on_axis);
    w.push_back(wi);
    previous = on_axis + wi * t.back();
  }
  const int m = static_cast<int>(a.size());
  if (m == 0) return (p - previous).norm() + slides;
  // Segment k < m − 1 joins f_k and f_{k+1}; segment m − 1 joins f_{m−1} and p.
  const auto segment = [&](int k, const VecX& x) -> Eigen::Vector3d {
    const Eigen::Vector3d from = a[k] + x(k) * w[k];
    return k + 1 < m ? Eigen::Vector3d(a[k + 1] + x(k + 1) * w[k + 1] - from) : Eigen::Vector3d(p - from);
  };
  const auto length = [&](const VecX& x) {
    double sum = 0.0;
    for (int k = 0; k < m; ++k) sum += segment(k, x).norm();
    return sum;
  };
  VecX x = Eigen::Map<const VecX>(t.data(), m);
  const double start = length(x);
  // Every segment perpendicular to the axes at its ends (a planar arm: every point in one plane):
  // R's derivative in each t_k is 0 there, so the start is the least R (R is convex) and the
  // iteration could not tighten it.
  bool stationary = true;
  for (int k = 0; k < m; ++k) {
    const Eigen::Vector3d r = segment(k, x);
    stationary = stationary && w[k].dot(r) == 0.0 && (k + 1 == m || w[k + 1].dot(r) == 0.0);
  }
  if (stationary) return start + slides;
  double best = start;
  MatX A = MatX::Zero(3 * m, m);
  VecX b(3 * m);
  double eps = start;
  for (int iteration = 0; iteration < kIterations; ++iteration) {
    // min Σ_k |r_k(x)|² / √(|r_k(x_old)|² + ε²): rows √weight · (r_k = const + columns·x).
    A.setZero();
    for (int k = 0; k < m; ++k) {
      const double s = 1.0 / std::sqrt(std::hypot(segment(k, x).norm(), eps));
      const Eigen::Vector3d constant = (k + 1 < m ? a[k + 1] : p) - a[k];
      b.segment<3>(3 * k) = -s * constant;
      A.block<3, 1>(3 * k, k) = -s * w[k];
      if (k + 1 < m) A.block<3, 1>(3 * k, k + 1) = s * w[k + 1];
    }
    const VecX next = A.completeOrthogonalDecomposition().solve(b);
    if (!next.allFinite()) break;
    x = next;
    best = std::min(best, length(x));
    eps = std::max(eps * kShrink, 1e-12 * start);
  }
  // Kept only when it tightens the bound beyond rounding, so an arm whose points that follow the
  // links are already optimal (a planar arm) keeps that sum exactly.
  const double reach = best < start * (1.0 - 1e-9) ? best : start;
  return reach + slides;
}

}  // namespace fdcmac
