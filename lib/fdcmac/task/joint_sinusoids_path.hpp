// JointSinusoidsPath: a joint-space reference, each joint a sum of sinusoids (sinusoid_sum.hpp),
// the classic persistently exciting signal of adaptive control. The lap is `period`, which
// every term's frequency must divide (f·T a whole number), so the reference is periodic.
// The end-effector reference follows from forward kinematics (SPEC §1):
//   p = FK(q),  ṗ = J q̇,  p̈ = J q̈ + J̇ q̇
#pragma once

#include <array>

#include "fdcmac/model/arm.hpp"
#include "fdcmac/task/path.hpp"
#include "fdcmac/task/sinusoid_sum.hpp"

namespace fdcmac {

struct JointSinusoidsParams {
  std::array<SinusoidSum, 2> joints;  // rad; offsets default to 0
  double period = 12.0;               // s
};

class JointSinusoidsPath : public Path {
 public:
  // Throws std::invalid_argument if the period is not finite and > 0, a term is not finite,
  // has a negative frequency, or a frequency whose f·T is not whole (to 1e-9).
  JointSinusoidsPath(const JointSinusoidsParams& params, const ArmParams& arm);

  double lap_time() const override { return params_.period; }
  CartesianReference cartesian(double t) const override;
  JointReference joint(double t) const override;

 private:
  ArmParams arm_;
  JointSinusoidsParams params_;
};

}  // namespace fdcmac
