// JointReferenceN: an n-joint reference at one instant (the dynamic-size JointReference of
// square_task.hpp), and JointReferenceSource, what the n-joint simulator follows: a periodic
// joint-space reference with exact q̇d and q̈d (task/joint_task.hpp; the two-link square through
// task/square_joint_reference.hpp). Defined in task/ because references are made here;
// control/controller_n.hpp takes JointReferenceN as the controller's input.
#pragma once

#include <Eigen/Core>

namespace fdcmac {

struct JointReferenceN {
  Eigen::VectorXd q, dq, ddq;  // rad, rad/s, rad/s²
};

class JointReferenceSource {
 public:
  virtual ~JointReferenceSource() = default;
  virtual int joints() const = 0;
  virtual double lap_time() const = 0;             // s; the reference repeats with this period
  virtual JointReferenceN at(double t) const = 0;  // t ≥ 0, s since the start of the run
};

}  // namespace fdcmac
