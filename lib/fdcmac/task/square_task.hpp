// SquareTask: the reference trajectory of the thesis (SPEC §2, thesis ch. 4.2, placement [E11]).
//
// The end-effector traces a square of side `side`, starting at rest at its first corner. Each
// side is three sections of `section_time` each, with acceleration +a, 0, −a along the side:
//   s(τ) = ½ a τ²                           τ ∈ [0, T]
//        = ½ a T² + a T (τ − T)              τ ∈ [T, 2T]
//        = 3/2 a T² + a T u − ½ a u²         τ ∈ [2T, 3T], u = τ − 2T
// so s(3T) = 2 a T² must equal the side; the velocity is continuous and zero at every corner.
// One lap (one iteration) is 4 sides = 12 T. The joint reference is exact and analytic:
//   qd = IK(pd),  q̇d = J⁻¹ ṗd,  q̈d = J⁻¹ (p̈d − J̇ q̇d)               (SPEC §2)
// The whole path is checked at construction (reachable on the IK branch, away from the
// singularity), so cartesian() and joint() never throw for t ≥ 0. It is an IkPath (path_ik.hpp).
#pragma once

#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/types.hpp"
#include "fdcmac/task/path_ik.hpp"

namespace fdcmac {

struct SquareTaskParams {
  Vec2 center{0.0, 1.2};        // m  [E11]
  double side = 0.2;            // m
  double accel = 0.1;           // m/s², magnitude of the accel/decel sections
  double section_time = 1.0;    // s; each side = accel, cruise, decel section
  bool counter_clockwise = true;
};

class SquareTask final : public IkPath {
 public:
  // Smallest |sin q2| accepted anywhere on the path: J⁻¹ grows like 1/(L1 L2 |sin q2|).
  static constexpr double kMinAbsSinQ2 = 1e-3;

  // Throws std::invalid_argument if side, accel or section_time is not finite and > 0, if the
  // centre is not finite, or if side ≠ 2·accel·section_time² (relative 1e-9); throws
  // std::domain_error if a corner or a sampled path point is unreachable on the IK branch or
  // has |sin q2| < kMinAbsSinQ2.
  SquareTask(const SquareTaskParams& params, const ArmParams& arm);

  double side_time() const { return 3.0 * params_.section_time; }
  double lap_time() const override { return 12.0 * params_.section_time; }

  // Corner k = 0..3 in the order visited; corner 0 = centre + (−side/2, −side/2).
  // Throws std::out_of_range for other k.
  Vec2 corner(int k) const;

  // Cartesian reference at time t ≥ 0 (periodic over laps). Throws std::invalid_argument if
  // t is negative or not finite.
  CartesianReference cartesian(double t) const override;

 private:
  SquareTaskParams params_;
  Vec2 corners_[4];
  Vec2 directions_[4];  // unit vector of side k, from corner k to corner k+1
};

}  // namespace fdcmac
