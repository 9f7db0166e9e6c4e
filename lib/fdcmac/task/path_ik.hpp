// The IK step from an end-effector reference to the joint reference (SPEC §2), shared by every
// Cartesian path:
//   qd = IK(pd)  (branch q1 ∈ [0, π], q2 ∈ [−π, 0]),  q̇d = J⁻¹ ṗd,  q̈d = J⁻¹ (p̈d − J̇ q̇d)
#pragma once

#include "fdcmac/model/arm.hpp"
#include "fdcmac/task/path.hpp"

namespace fdcmac {

// Throws std::domain_error (from inverse_kinematics) if p is unreachable; J must be invertible
// (|sin q2| > 0), which check_path guarantees along a loaded path.
JointReference joint_reference(const ArmParams& arm, const CartesianReference& c);

}  // namespace fdcmac
