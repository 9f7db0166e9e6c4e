// SquareJointReference: the two-link square task (SPEC §2, task/square_task.hpp) as a
// JointReferenceSource, so the n-joint simulator can run the thesis task on a two-joint arm
// (e.g. configs/robots/two_link.urdf) and be compared with the two-link pipeline. The values are
// SquareTask::joint(t), copied.
#pragma once

#include "fdcmac/task/joint_reference.hpp"
#include "fdcmac/task/square_task.hpp"

namespace fdcmac {

class SquareJointReference final : public JointReferenceSource {
 public:
  explicit SquareJointReference(const SquareTask& task) : task_(task) {}

  int joints() const override { return 2; }
  double lap_time() const override { return task_.lap_time(); }
  JointReferenceN at(double t) const override {
    const JointReference r = task_.joint(t);
    return JointReferenceN{r.q, r.dq, r.ddq};
  }

 private:
  const SquareTask& task_;
};

}  // namespace fdcmac
