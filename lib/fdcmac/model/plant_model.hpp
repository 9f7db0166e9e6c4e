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

  // One RK4 step of the plant: rk4_step (model/rk4.hpp) of Arm::state_derivative with each
  // stage's sin q2 and cos q2 by sincos_near from the step's own, written out on scalars — every
  // operation of the Eigen form in its order (each entry of a fixed-size expression is its own
  // scalar expression), so the same bits without the temporaries (tests/unit/model/plant_test.cpp
  // compares the two with ==). The torque of stage i (0: t, 1 and 2: t + dt/2, 3: t + dt) at the
  // stage state s[0..3] is stage_torque(i, s): the held τ alone for the autonomous plant, with
  // friction and the disturbance of that time for the time-varying one (model/plant_impl.hpp).
  template <class StageTorque>
  static Vec4 rk4_step(const Arm& a, const Vec4& x, double dt, StageTorque&& stage_torque) {
    const double p1 = a.p1(), p2 = a.p2(), p3 = a.p3();
    const bool gravity = a.has_gravity();
    const SinCos t0 = sincos_memo(x(1));
    // ẋ at the stage state s: [q̇; M⁻¹(τ − V − G)] as Arm::state_derivative computes it.
    const auto derivative = [&](int stage, const double* s, double* k) {
      const Vec2 tau = stage_torque(stage, s);
      const SinCos t2 = sincos_near(s[1], x(1), t0);
      const double dq0 = s[2], dq1 = s[3];
      const double h = -p3 * t2.sin;
      double b0 = h * dq1 * (2.0 * dq0 + dq1);
      double b1 = -h * dq0 * dq0;
      if (gravity) {
        const Vec2 g = a.gravity_vector(Vec2(s[0], s[1]));
        b0 += g(0);
        b1 += g(1);
      }
      const double r0 = tau(0) - b0, r1 = tau(1) - b1;
      const double m11 = p1 + p2 + 2.0 * p3 * t2.cos;
      const double m12 = p2 + p3 * t2.cos;
      const double inv_det = 1.0 / (p1 * p2 - p3 * p3 * t2.cos * t2.cos);
      const double i00 = p2 * inv_det, i01 = -m12 * inv_det, i11 = m11 * inv_det;
      k[0] = dq0;
      k[1] = dq1;
      k[2] = i00 * r0 + i01 * r1;
      k[3] = i01 * r0 + i11 * r1;
    };
    const double half = 0.5 * dt;
    const double x0[4] = {x(0), x(1), x(2), x(3)};
    double k1[4], k2[4], k3[4], k4[4], s[4];
    derivative(0, x0, k1);
    for (int i = 0; i < 4; ++i) s[i] = x0[i] + half * k1[i];
    derivative(1, s, k2);
    for (int i = 0; i < 4; ++i) s[i] = x0[i] + half * k2[i];
    derivative(2, s, k3);
    for (int i = 0; i < 4; ++i) s[i] = x0[i] + dt * k3[i];
    derivative(3, s, k4);
    const double sixth = dt / 6.0;
    Vec4 next;
    for (int i = 0; i < 4; ++i) next(i) = x0[i] + sixth * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
    return next;
  }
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
