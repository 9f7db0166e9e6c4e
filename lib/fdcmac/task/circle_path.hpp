// CirclePath: a circle of radius r about c, once per lap, from the start angle φ0:
//   θ = φ0 ± 2π σ(t)       (σ: lap_phase.hpp; + counter-clockwise)
//   p = c + r [cos θ, sin θ]
//   ṗ = r θ̇ [−sin θ, cos θ]
//   p̈ = r θ̈ [−sin θ, cos θ] − r θ̇² [cos θ, sin θ]
#pragma once

#include "fdcmac/task/cartesian_path.hpp"
#include "fdcmac/task/lap_phase.hpp"

namespace fdcmac {

struct CircleParams {
  Vec2 center{0.0, 1.2};   // m
  double radius = 0.1;     // m
  double period = 12.0;    // s, one lap
  double start_angle = 0;  // rad, φ0: the start point is c + r [cos φ0, sin φ0]
  bool counter_clockwise = true;
  LapTiming timing = LapTiming::rest_to_rest;
};

class CirclePath : public CartesianPath {
 public:
  // Throws std::invalid_argument if the radius is not finite and > 0 or the period invalid.
  CirclePath(const CircleParams& params);
  const CircleParams& params() const { return params_; }

 protected:
  CartesianReference at_lap_time(double tl) const override;

 private:
  CircleParams params_;
};

// θ, θ̇, θ̈ of a curve parameterised by an angle that turns once per lap (circle, figure-eight).
ScalarReference lap_angle(double tl, double period, LapTiming timing, double start_angle, bool counter_clockwise);

}  // namespace fdcmac
