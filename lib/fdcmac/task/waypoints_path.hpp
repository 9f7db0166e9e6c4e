// WaypointsPath: a closed minimum-jerk path through points P_0 … P_{n−1} (n ≥ 3) reached at
// times t_0 = 0 < t_1 < … < t_{n−1} < T (the lap), back to P_0 at T. Segment i runs from P_i to
// P_{i+1} (P_n = P_0, t_n = T) with the minimum-jerk quintic m (min_jerk.hpp), τ = (t − t_i)/Δ_i:
//   p = P_i + (P_{i+1} − P_i) m(τ),  ṗ = (P_{i+1} − P_i) m′(τ)/Δ_i,  p̈ = (P_{i+1} − P_i) m″(τ)/Δ_i²
// It stops at every point (velocity and acceleration zero there), so it is C² everywhere,
// across laps included: the minimum-jerk path through via-points constrained to rest at each.
#pragma once

#include <vector>

#include "fdcmac/task/cartesian_path.hpp"

namespace fdcmac {

struct WaypointsParams {
  std::vector<Vec2> points;   // m
  std::vector<double> times;  // s, the time of each point; times[0] = 0
  double period = 12.0;       // s, one lap: back at points[0]
};

class WaypointsPath : public CartesianPath {
 public:
  // Throws std::invalid_argument for fewer than 3 points, as many times as points not given,
  // times[0] ≠ 0, times not strictly increasing or not below the period, a non-finite point.
  WaypointsPath(const WaypointsParams& params, const ArmParams& arm);

 protected:
  CartesianReference at_lap_time(double tl) const override;

 private:
  WaypointsParams params_;
};

// Equally spaced times for n points over a lap: t_i = i·T/n.
std::vector<double> equal_times(std::size_t n, double period);

}  // namespace fdcmac
