// The thesis's two-link arm (Table 4.2: m1 = m2 = 0.6 kg, L1 = L2 = 1 m) as either model type of
// the pipeline (model/arm_model.hpp), for the template tests of the laws written once: the closed
// form Arm, and configs/robots/two_link.urdf as an ArmDynamics (UrdfArm: recursive Newton–Euler,
// an independent computation of the same M, V and G), with gravity g along −y of the plane.
#pragma once

#include <memory>

#include "robot_files.hpp"

#include "fdcmac/control/controller.hpp"
#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/urdf_arm.hpp"

namespace fdcmac::test {

template <class Model>
struct TwoLinkModel;

template <>
struct TwoLinkModel<Arm> {
  static Arm make(double gravity = 0.0) {
    ArmParams p;
    p.gravity = gravity;
    return Arm(p);
  }
  static Vec2 vec(const Vec2& v) { return v; }
  static const Arm& ref(const Arm& model) { return model; }
};

template <>
struct TwoLinkModel<ArmDynamics> {
  static std::unique_ptr<UrdfArm> make(double gravity = 0.0) {
    return UrdfArm::from_file(robot("two_link.urdf"), Eigen::Vector3d(0.0, -gravity, 0.0));
  }
  static VecX vec(const Vec2& v) { return VecX(v); }
  static const ArmDynamics& ref(const std::unique_ptr<UrdfArm>& model) { return *model; }
};

// A control input of model type `Model` from two-link values.
template <class Model>
ControlInputT<Model> two_link_input(const Vec2& q, const Vec2& dq, const Vec2& qd, const Vec2& dqd, const Vec2& ddqd) {
  using M = TwoLinkModel<Model>;
  ControlInputT<Model> in;
  in.q = M::vec(q);
  in.dq = M::vec(dq);
  in.ref.q = M::vec(qd);
  in.ref.dq = M::vec(dqd);
  in.ref.ddq = M::vec(ddqd);
  return in;
}

}  // namespace fdcmac::test
