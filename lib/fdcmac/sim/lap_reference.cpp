#include "fdcmac/sim/lap_reference.hpp"

namespace fdcmac {

LapReference lap_reference(const Path& path, double dt, std::int64_t lap_steps, std::int64_t max_tabulated) {
  return LapReference([&path](double t, JointReference& joint, Vec2& tool) { path.joint_and_point(t, joint, tool); }, dt, lap_steps,
                      max_tabulated);
}

LapReferenceT<ArmDynamics> lap_reference(const JointReferenceSource& task, const ArmDynamics& arm, double dt, std::int64_t lap_steps,
                            std::int64_t max_tabulated) {
  return LapReferenceT<ArmDynamics>([&task, &arm](double t, JointReferenceT<VecX>& joint, Eigen::Vector3d& tool) {
    joint = task.at(t);
    tool = arm.tool_position(joint.q);
  }, dt, lap_steps, max_tabulated);
}

LapReferenceT<ArmDynamics> lap_reference(const Path& path, const ArmDynamics& arm, double dt, std::int64_t lap_steps) {
  return LapReferenceT<ArmDynamics>([&path, &arm](double t, JointReferenceT<VecX>& joint, Eigen::Vector3d& tool) {
    const JointReference r = path.joint(t);
    joint = JointReferenceT<VecX>{r.q, r.dq, r.ddq};
    tool = arm.tool_position(joint.q);
  }, dt, lap_steps);
}

}  // namespace fdcmac
