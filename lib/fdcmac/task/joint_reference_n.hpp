// JointReferenceN: an n-joint reference at one instant (the dynamic-size JointReference of
// square_task.hpp). Defined in task/ because references are made here; control/controller_n.hpp
// takes it as the controller's input.
#pragma once

#include <Eigen/Core>

namespace fdcmac {

struct JointReferenceN {
  Eigen::VectorXd q, dq, ddq;  // rad, rad/s, rad/s²
};

}  // namespace fdcmac
