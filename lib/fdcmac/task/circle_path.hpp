// The circle: radius r about c, once per lap, from the start angle φ0:
//   θ = φ0 ± 2π σ(t)       (σ: lap_phase.hpp, lap_angle; + counter-clockwise)
//   p = c + r [cos θ, sin θ]
//   ṗ = r θ̇ [−sin θ, cos θ]
//   p̈ = r θ̈ [−sin θ, cos θ] − r θ̇² [cos θ, sin θ]
#pragma once

#include <memory>

#include "fdcmac/task/lap_phase.hpp"
#include "fdcmac/task/plane_trajectory.hpp"

namespace fdcmac {

struct CircleParams {
  Vec2 center{0.0, 1.2};   // m
  double radius = 0.1;     // m
  double period = 12.0;    // s, one lap
  double start_angle = 0;  // rad, φ0: the start point is c + r [cos φ0, sin φ0]
  bool counter_clockwise = true;
  LapTiming timing = LapTiming::rest_to_rest;
};

// Throws std::invalid_argument if the radius is not finite and > 0 or the period invalid.
std::unique_ptr<PlaneTrajectory> make_circle_path(const CircleParams& params);

}  // namespace fdcmac
