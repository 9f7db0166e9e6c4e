// The phase of a closed curve traversed once per lap, σ(t) ∈ [0, 1], with σ̇ and σ̈ (per second):
//   constant_speed:  σ = t/T,             σ̇ = 1/T,          σ̈ = 0
//   rest_to_rest:    σ = m(t/T),          σ̇ = m′(t/T)/T,    σ̈ = m″(t/T)/T²
// where m is the minimum-jerk quintic (min_jerk.hpp): the curve starts each lap from rest and
// stops at its start point at the lap end, C² across laps. constant_speed is periodic with a
// constant speed, but starts with a velocity step from the arm's rest at t = 0.
#pragma once

#include "fdcmac/task/scalar_reference.hpp"

namespace fdcmac {

enum class LapTiming { constant_speed, rest_to_rest };

// tl ∈ [0, period], period > 0.
ScalarReference lap_phase(double tl, double period, LapTiming timing);

// θ, θ̇, θ̈ of a curve parameterised by an angle that turns once per lap (circle, figure-eight):
//   θ = start_angle ± 2π σ(tl)   (+ counter-clockwise)
ScalarReference lap_angle(double tl, double period, LapTiming timing, double start_angle, bool counter_clockwise);

}  // namespace fdcmac
