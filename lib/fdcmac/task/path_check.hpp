// The load-time check of every path but the square (which keeps its own, square_task.hpp):
// the lap is sampled at t_i = i·T/N, i = 0 … N−1, and at each sample
//   - the point must be reachable on the IK branch (q1 ∈ [0, π], q2 ∈ [−π, 0]),
//   - |sin q2| ≥ min_abs_sin_q2: J⁻¹ grows like 1/(L1 L2 |sin q2|), so a path through (or near)
//     the stretched or folded arm would ask for unbounded joint speeds,
//   - |ṗ| ≤ max_speed and |p̈| ≤ max_accel.
// The first failing sample is reported with its time and point. N = 4000 per lap: at the
// default limit of 1 m/s and a 12 s lap, samples are at most 3 mm apart. A path of pieces
// (PlaneTrajectory::segment_starts: waypoints, a file's samples) is sampled besides at kSegmentSamples
// points of each piece, its ends and midpoint included, and at the two acceleration peaks of a
// rest-to-rest segment, so a piece shorter than T/N (a waypoint segment of 1 ms) cannot slip
// between the lap's samples, and a `stop` segment's speed and acceleration maxima (closed forms
// below) are checked exactly. The `spline` and file pieces' maxima are sampled, not bounded.
#pragma once

#include <stdexcept>

#include "fdcmac/task/path.hpp"

namespace fdcmac {

struct PathLimits {
  double max_speed = 1.0;         // m/s, end-effector speed
  double max_accel = 10.0;        // m/s², end-effector acceleration
  double min_abs_sin_q2 = 0.05;   // the singularity margin: |q2| ≥ 2.9° from stretched or folded
};

inline constexpr int kSegmentSamples = 16;
// Where a rest-to-rest minimum-jerk segment (min_jerk.hpp, the waypoints' `stop` profile) is
// fastest and accelerates most, as fractions of the segment: its speed |D| m′(s)/Δ peaks at
// s = 1/2 (15/8 |D|/Δ), its acceleration |D| m″(s)/Δ² at s = 1/2 ∓ √3/6 (10/√3 |D|/Δ²), where
// m‴(s) = 60(1 − 6s + 6s²) vanishes. Each piece is sampled there too.
inline constexpr double kRestToRestAccelPeak = 0.5 - 0.28867513459481288225;  // 1/2 − √3/6

// Throws std::domain_error "at t = … s, p = (x, y) m: <why>" for the first bad sample.
void check_path(const Path& path, const PathLimits& limits, int samples = 4000);

}  // namespace fdcmac
