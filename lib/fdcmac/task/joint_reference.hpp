// JointReferenceT: a joint-space reference at one instant (qd, q̇d, q̈d), one entry per joint of
// the arm model's vector type (model/arm_model.hpp): JointReference for the two-link arm (what a
// Path gives, task/path.hpp), JointReferenceT<VecX> for a chain. JointReferenceSource is what a chain
// follows in the simulator: a periodic joint-space reference with exact q̇d and q̈d
// (task/joint_task.hpp, task/cartesian_joint_reference.hpp; a two-link Path runs on a two-joint
// chain directly, sim/simulator.hpp). Defined in
// task/ because references are made here; control/controller.hpp takes it as the controller's input.
#pragma once

#include "fdcmac/model/types.hpp"

namespace fdcmac {

template <class Vec>
struct JointReferenceT {
  Vec q, dq, ddq;  // rad, rad/s, rad/s²
};

using JointReference = JointReferenceT<Vec2>;

class JointReferenceSource {
 public:
  virtual ~JointReferenceSource() = default;
  virtual int joints() const = 0;
  virtual double lap_time() const = 0;             // s; the reference repeats with this period
  virtual JointReferenceT<VecX> at(double t) const = 0;  // t ≥ 0, s since the start of the run
};

}  // namespace fdcmac
