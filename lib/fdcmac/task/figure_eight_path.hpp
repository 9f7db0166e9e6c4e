// The figure-eight: the lemniscate of Gerono, once per lap, crossing itself at the centre c:
//   θ as for the circle (lap_phase.hpp: lap_angle), a = half-width
//   p = c + [a sin θ,  a sin θ cos θ]            = c + a [sin θ, ½ sin 2θ]
//   ṗ = a θ̇ [cos θ, cos 2θ]
//   p̈ = a θ̈ [cos θ, cos 2θ] − a θ̇² [sin θ, 2 sin 2θ]
// It spans ±a in x and ±a/2 in y; at θ = 0 it passes the centre heading (+x, +y)·a θ̇.
// (Gerono rather than Bernoulli: its parameterisation is a trigonometric polynomial, so the
// derivatives are exact and the speed never vanishes at constant θ̇.)
#pragma once

#include <memory>

#include "fdcmac/task/lap_phase.hpp"
#include "fdcmac/task/plane_trajectory.hpp"

namespace fdcmac {

struct FigureEightParams {
  Vec2 center{0.0, 1.2};   // m, the crossing point
  double half_width = 0.1; // m, a
  double period = 12.0;    // s, one lap
  double start_angle = 0;  // rad, θ at the lap start
  bool counter_clockwise = true;  // the sign of θ̇
  LapTiming timing = LapTiming::rest_to_rest;
};

// Throws std::invalid_argument if half_width is not finite and > 0 or the period invalid.
std::unique_ptr<PlaneTrajectory> make_figure_eight_path(const FigureEightParams& params);

}  // namespace fdcmac
