// WaypointsPath: a closed path through points P_0 … P_{n−1} (n ≥ 3) reached at times
// t_0 = 0 < t_1 < … < t_{n−1} < T (the lap), back to P_0 at T. Segment i runs from P_i to
// P_{i+1} (P_n = P_0, t_n = T, Δ_i = t_{i+1} − t_i, τ = t − t_i). Two profiles:
//
// `stop`: rest-to-rest minimum-jerk quintic m (min_jerk.hpp) per segment, s = τ/Δ_i:
//   p = P_i + (P_{i+1} − P_i) m(s),  ṗ = (P_{i+1} − P_i) m′(s)/Δ_i,  p̈ = (P_{i+1} − P_i) m″(s)/Δ_i²
// It stops at every point (velocity and acceleration zero there): C² everywhere, laps included.
//
// `spline`: the periodic minimum-jerk interpolant, the minimiser of ∫₀ᵀ ‖p⃛‖² dt over
// T-periodic p with p(t_i) = P_i. Its Euler–Lagrange equation p⁽⁶⁾ = 0 between knots makes it a
// quintic per segment, and the free variation at each knot makes it C⁴ there (the jump of p⁽⁴⁾
// and of p⁽³⁾ are the boundary terms of the variation: both must vanish). A quintic on
// [0, Δ] is fixed by p, v = ṗ, a = p̈ at both ends (p_0, v_0, a_0; p_1, v_1, a_1, D = p_1 − p_0):
//   p(τ) = p_0 + v_0 τ + a_0 τ²/2 + c_3 τ³ + c_4 τ⁴ + c_5 τ⁵,
//   c_3 = (20D − (12v_0 + 8v_1)Δ − (3a_0 − a_1)Δ²)/(2Δ³)
//   c_4 = (−30D + (16v_0 + 14v_1)Δ + (3a_0 − 2a_1)Δ²)/(2Δ⁴)
//   c_5 = (12D − 6(v_0 + v_1)Δ − (a_0 − a_1)Δ²)/(2Δ⁵)
// so its jerk j = p⃛ and snap s = p⁽⁴⁾ at the ends are
//   j(0) = 6c_3            = (60D − (36v_0 + 24v_1)Δ − (9a_0 − 3a_1)Δ²)/Δ³
//   j(Δ) = 6c_3+24c_4Δ+60c_5Δ² = (60D − (24v_0 + 36v_1)Δ − (3a_0 − 9a_1)Δ²)/Δ³
//   s(0) = 24c_4           = (−360D + (192v_0 + 168v_1)Δ + (36a_0 − 24a_1)Δ²)/Δ⁴
//   s(Δ) = 24c_4+120c_5Δ   = (360D − (168v_0 + 192v_1)Δ + (36a_1 − 24a_0)Δ²)/Δ⁴
// (j(Δ), s(Δ) also follow from j(0), s(0) by time reversal τ → Δ − τ: v → −v, j → −j.)
// With the unknowns v_i, a_i at every knot (2 per knot per axis), C³ and C⁴ at knot i, between
// segment i − 1 (ending there) and segment i (starting there), indices mod n, are
//   j_{i−1}(Δ_{i−1}) = j_i(0),   s_{i−1}(Δ_{i−1}) = s_i(0):
// a cyclic 2n×2n linear system, the same matrix for x and y (two right-hand sides), solved
// once at construction (Eigen dense LU with full pivoting). It is regular: the difference of
// two solutions is a periodic C⁴ piecewise quintic through zero at every knot whose jerk
// integral (the quadratic form) is zero, hence zero jerk, hence constant, hence 0.
#pragma once

#include <array>
#include <vector>

#include "fdcmac/task/cartesian_path.hpp"

namespace fdcmac {

enum class WaypointsProfile { spline, stop };

struct WaypointsParams {
  std::vector<Vec2> points;   // m
  std::vector<double> times;  // s, the time of each point; times[0] = 0
  double period = 12.0;       // s, one lap: back at points[0]
  WaypointsProfile profile = WaypointsProfile::spline;
};

class WaypointsPath : public CartesianPath {
 public:
  // Largest number of points of the `spline` profile (its dense 2n×2n solve costs O(n³)).
  static constexpr std::size_t kMaxSplinePoints = 1000;

  // Throws std::invalid_argument for fewer than 3 points, as many times as points not given,
  // times[0] ≠ 0, times not strictly increasing or not below the period, a non-finite point,
  // more than kMaxSplinePoints points for the `spline` profile.
  WaypointsPath(const WaypointsParams& params);

  // The `spline` profile's derivative of order k ∈ [0, 5] of segment i's quintic at
  // τ = t − t_i ∈ [0, Δ_i] (m/s^k): both sides of a knot, for tests and the jerk.
  Vec2 segment_derivative(std::size_t i, double tau, int k) const;

 std::vector<double> segment_starts() const override { return params_.times; }

 protected:
  CartesianReference at_lap_time(double tl) const override;

 private:
  WaypointsParams params_;
  std::vector<std::array<Vec2, 6>> quintics_;  // spline: c_0 … c_5 of each segment, in τ (s)
};

// Equally spaced times for n points over a lap: t_i = i·T/n.
std::vector<double> equal_times(std::size_t n, double period);

}  // namespace fdcmac
