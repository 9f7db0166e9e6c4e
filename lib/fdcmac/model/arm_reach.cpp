// arm_reach (lib/fdcmac/model/arm_reach.hpp).
#include "fdcmac/model/arm_reach.hpp"

#include <cmath>
#include <limits>

namespace fdcmac {

double arm_reach(const ArmDynamics& arm) {
  const int n = arm.joints();
  const VecX zero = VecX::Zero(n);
  const Eigen::Vector3d p = arm.tool_pose(zero).translation();
  const MatX J = arm.jacobian(zero);
  double reach = 0.0;
  Eigen::Vector3d previous = Eigen::Vector3d::Zero();  // the base origin, to pick f_1
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d w = J.block<3, 1>(3, i);
    // A unit axis for a revolute joint; 1e-9 only tells it from a prismatic joint's zero.
    if (!(std::abs(w.norm() - 1.0) <= 1e-9)) return std::numeric_limits<double>::infinity();
    const Eigen::Vector3d on_axis = p + w.cross(J.block<3, 1>(0, i));
    const Eigen::Vector3d foot = on_axis + w * w.dot(previous - on_axis);  // f_i: nearest f_{i−1}
    if (i > 0) reach += (foot - previous).norm();
    previous = foot;
  }
  return reach + (p - previous).norm();
}

}  // namespace fdcmac
