// PlantModel<Model>: how a plant (model/plant.hpp) holds its arm model and the few operations
// whose form depends on the model type (model/arm_model.hpp) — the plant is written once on top:
// the two-link closed form is held by value (the thesis's arithmetic, inlined in the plant's
// RK4 step), a chain through its ArmDynamics interface. A scheduled payload is the model with
// the mass added (Arm: m2 += kg; ArmDynamics::with_payload: a point mass at the tool frame).
#pragma once

#include <memory>
#include <stdexcept>

#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/arm_dynamics.hpp"
#include "fdcmac/model/arm_kinematics.hpp"
#include "fdcmac/model/arm_model.hpp"
#include "fdcmac/model/trig_memo.hpp"

namespace fdcmac {

template <class Model>
struct PlantModel;

template <>
struct PlantModel<Arm> {
  using Argument = const ArmParams&;  // what a plant is built from
  using Holder = Arm;
  static Arm hold(const ArmParams& p) { return Arm(p); }
  static const Arm& get(const Arm& a) { return a; }
  static int joints(const Arm& /*a*/) { return ArmTraits<Arm>::kJoints; }
  // Built even for 0 kg (the plant selects it only while a payload is carried).
  static Arm with_payload(const Arm& a, double kg) {
    ArmParams p = a.params();
    p.m2 += kg;
    return Arm(p);
  }
  // cos q2 and sin q2 are those the controller and the first RK4 stage use at this state.
  static Vec2 tool_position(const Arm& a, const Vec2& q) { return forward_kinematics(a.params(), q, sincos_memo(q(1))); }
  static double kinetic_energy(const Arm& a, const Vec4& x) { return a.kinetic_energy(x.head<2>(), x.tail<2>()); }

  // One RK4 step of the autonomous plant (no friction, no disturbance): rk4_step (model/rk4.hpp)
  // of Arm::state_derivative with each stage's sin q2 and cos q2 by sincos_near from the step's
  // own, written out on scalars — every operation of the Eigen form in its order (each entry of
  // a fixed-size expression is its own scalar expression), so the same bits without the
  // temporaries (tests/unit/model/plant_test.cpp compares the two with ==).
  // Defined in plant_two_link.cpp. (Compiled for AVX2 as well, with target_clones, it took 57
  // fewer instructions a step but ~35 ns more a step on an AMD EPYC: not kept.)
  static Vec4 autonomous_step(const Arm& a, const Vec4& x, double dt, const Vec2& tau);
};

template <>
struct PlantModel<ArmDynamics> {
  using Argument = std::unique_ptr<ArmDynamics>;
  using Holder = std::unique_ptr<ArmDynamics>;
  static Holder hold(Holder a) {
    if (!a) throw std::invalid_argument("Plant: no arm");
    return a;
  }
  static const ArmDynamics& get(const Holder& a) { return *a; }
  static int joints(const Holder& a) { return a->joints(); }
  // Null for 0 kg: nothing is ever carried, so no second chain is built.
  static Holder with_payload(const Holder& a, double kg) { return kg > 0.0 ? a->with_payload(kg) : Holder{}; }
  static Eigen::Vector3d tool_position(const Holder& a, const VecX& q) { return a->tool_position(q); }
  static double kinetic_energy(const Holder& a, const VecX& x) {
    const Eigen::Index n = a->joints();
    const VecX dq = x.tail(n);
    return 0.5 * dq.dot(a->mass_matrix(x.head(n)) * dq);
  }
};

}  // namespace fdcmac
