// The plant options of issue 7 against closed forms and physical properties: friction
// dissipates, gravity conserves T + U, saturation bounds τ, the disturbance and the noise are the
// stated functions and distributions, the payload schedule switches the arm, and with every
// option off the plant step is the thesis's (bit for bit).
#include "fdcmac/model/plant.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <memory>
#include <vector>

#include <catch2/catch.hpp>
#include <Eigen/Cholesky>

#include "robot_files.hpp"

#include "fdcmac/control/computed_torque.hpp"
#include "fdcmac/model/arm_kinematics.hpp"
#include "fdcmac/model/arm_model.hpp"
#include "fdcmac/model/friction.hpp"
#include "fdcmac/model/rk4.hpp"
#include "fdcmac/model/urdf_arm.hpp"
#include "fdcmac/sim/simulator.hpp"
#include "fdcmac/task/square_task.hpp"

using namespace fdcmac;
using Approx = Catch::Detail::Approx;

namespace {

ArmParams vertical_arm(double gravity = 9.81) {
  ArmParams p;
  p.gravity = gravity;
  return p;
}

Vec4 state(double q1, double q2, double dq1, double dq2) {
  Vec4 x;
  x << q1, q2, dq1, dq2;
  return x;
}

}  // namespace

TEST_CASE("plant: with every option off a step is the thesis arm's RK4 step, bit for bit", "[plant]") {
  // The plant's step is RK4 of the arm's ẋ with each stage's sin q2 and cos q2 taken from the
  // step's start (sincos_memo: fast_sincos) by the angle-sum identities (sincos_near,
  // trig_memo.hpp): bit for bit that, and within 1e-14 of RK4 with libm's sin and cos at every
  // stage over 1000 steps.
  const ArmParams p;
  const Arm arm(p);
  const Plant plant(p);
  Vec4 x = state(2.6, -1.97, 0.3, -0.2);
  Vec4 y = x;
  Vec4 z = x;
  const Vec2 tau(0.07, -0.03);
  for (int k = 0; k < 1000; ++k) {
    const SinCos t2 = sincos_memo(x(1));
    const Vec4 x0 = x;
    x = rk4_step(x, 1e-3, [&](const Vec4& s) { return arm.state_derivative(s, tau, sincos_near(s(1), x0(1), t2)); });
    y = plant.step(k * 1e-3, y, 1e-3, tau);
    z = rk4_step(z, 1e-3, [&](const Vec4& s) {
      Vec4 dx;
      dx << s(2), s(3), arm.inverse_mass_matrix(s.head<2>()) * (tau - arm.coriolis_vector(s.head<2>(), s.tail<2>()));
      return dx;
    });
  }
  CHECK((x.array() == y.array()).all());
  CHECK((y - z).cwiseAbs().maxCoeff() <= 1e-14 * z.cwiseAbs().maxCoeff());
  CHECK_FALSE(plant.options().any());
}

TEST_CASE("plant: the vertical arm's step is its RK4 step with gravity, bit for bit", "[plant]") {
  // The written-out step (PlantModel<Arm>::rk4_step) adds G(q) of each stage as
  // Arm::state_derivative does: the same bits as rk4_step of it, over steps that swing the arm
  // under gravity (q̇ reaches about 4 rad/s, so the stages' elbow angles move).
  ArmParams p;
  p.gravity = 9.81;
  const Arm arm(p);
  const Plant plant(p);
  Vec4 x = state(1.2, -0.4, 0.0, 0.0);
  Vec4 y = x;
  const Vec2 tau(0.5, -0.2);
  for (int k = 0; k < 2000; ++k) {
    const SinCos t2 = sincos_memo(x(1));
    const Vec4 x0 = x;
    x = rk4_step(x, 1e-3, [&](const Vec4& s) { return arm.state_derivative(s, tau, sincos_near(s(1), x0(1), t2)); });
    y = plant.step(k * 1e-3, y, 1e-3, tau);
  }
  CHECK(x.tail<2>().cwiseAbs().maxCoeff() > 1.0);  // the arm did swing
  CHECK((x.array() == y.array()).all());
}

TEST_CASE("plant: the two-link step with friction and a random disturbance is RK4 of M q̈ = τ − τ_f + d − V − G at the stage times", "[plant]") {
  // The written-out step takes each stage's torque at its own state and time: τ − τ_f(q̇ of the
  // stage) + d(t, t + dt/2, t + dt/2, t + dt). Bit for bit the Eigen rk4_step of Arm's state
  // derivative with the stage's sincos_near, and within 1e-13 (relative) of RK4 over the plant's
  // own state derivative (libm's sin and cos of every stage), over steps that move the elbow.
  PlantOptions o;
  o.friction.viscous = Vec2(0.05, 0.08);
  o.friction.coulomb = Vec2(0.02, 0.03);
  o.friction.smoothing = 0.01;
  o.disturbance.type = DisturbanceType::random;
  o.disturbance.std_dev = Vec2(0.3, 0.2);
  o.disturbance.bandwidth = 2.0;
  o.disturbance.seed = 5;
  const Plant plant(ArmParams{}, o);
  const Plant other(ArmParams{}, o);  // its own disturbance: z's times do not reach y's
  const Disturbance d(o.disturbance);
  const Arm arm{ArmParams{}};
  const Vec2 tau(0.4, -0.25);
  const double dt = 1e-3;
  Vec4 x = state(0.3, 1.1, 0.0, 0.0);
  Vec4 y = x;
  Vec4 z = x;
  for (int k = 0; k < 2000; ++k) {
    const double t = k * dt;
    const SinCos t2 = sincos_memo(x(1));
    const Vec4 x0 = x;
    x = rk4_step(t, x, dt, [&](double ts, const Vec4& s) {
      Vec2 stage_tau = tau;
      for (int j = 0; j < 2; ++j) stage_tau(j) -= friction_torque(o.friction, s(2 + j), j);
      stage_tau += d(ts);
      return arm.state_derivative(s, stage_tau, sincos_near(s(1), x0(1), t2));
    });
    y = plant.step(t, y, dt, tau);
    z = rk4_step(t, z, dt, [&](double ts, const Vec4& s) { return other.state_derivative(ts, s, tau); });
  }
  CHECK(x.tail<2>().cwiseAbs().maxCoeff() > 0.5);  // the elbow moved
  CHECK((x.array() == y.array()).all());
  CHECK((y - z).cwiseAbs().maxCoeff() <= 1e-13 * z.cwiseAbs().maxCoeff());
}

TEST_CASE("plant: rk4 with time is exact for a cubic in t (Simpson's rule)", "[plant]") {
  // ẋ = 4t³ ⇒ x(1) − x(0) = 1; RK4 reduces to Simpson's rule, exact for cubics.
  const double x1 = rk4_step(0.0, 0.0, 1.0, [](double t, double) { return 4.0 * t * t * t; });
  CHECK(x1 == Approx(1.0).epsilon(1e-15));
  // And from t = 1 over dt = 0.5: x(1.5) − x(1) = 1.5⁴ − 1.
  CHECK(rk4_step(1.0, 0.0, 0.5, [](double t, double) { return 4.0 * t * t * t; }) == Approx(std::pow(1.5, 4) - 1.0).epsilon(1e-14));
}

TEST_CASE("plant: gravity vector is the gradient of the potential energy", "[plant]") {
  const Arm arm(vertical_arm());
  CHECK(arm.p4() == Approx((0.6 + 0.6) * 1.0 * 9.81));
  CHECK(arm.p5() == Approx(0.6 * 1.0 * 9.81));
  // Stretched along +x: G = [p4 + p5, p5]; pointing straight up: no gravity torque.
  CHECK(arm.gravity_vector(Vec2(0.0, 0.0)).isApprox(Vec2(arm.p4() + arm.p5(), arm.p5())));
  CHECK(arm.gravity_vector(Vec2(kPi / 2, 0.0)).norm() < 1e-14);
  const double h = 1e-6;
  for (const Vec2& q : {Vec2(0.3, -1.2), Vec2(2.6, -1.97), Vec2(-1.0, 2.5)}) {
    const Vec2 grad((arm.potential_energy(q + Vec2(h, 0)) - arm.potential_energy(q - Vec2(h, 0))) / (2 * h),
                    (arm.potential_energy(q + Vec2(0, h)) - arm.potential_energy(q - Vec2(0, h))) / (2 * h));
    CHECK((grad - arm.gravity_vector(q)).norm() < 1e-7);
  }
  // The horizontal arm has none.
  CHECK(Arm(ArmParams{}).gravity_vector(Vec2(0.3, 0.4)).isZero(0.0));
  CHECK_FALSE(Arm(ArmParams{}).has_gravity());
}

TEST_CASE("plant: the unforced vertical arm without friction conserves kinetic plus potential energy", "[plant]") {
  const Plant plant(vertical_arm());
  Vec4 x = state(0.4, -0.9, 0.5, -0.3);
  const double e0 = plant.energy(x);
  double worst = 0.0;
  for (int k = 0; k < 10000; ++k) {  // 10 s at 1 ms; the arm swings through large angles
    x = plant.step(k * 1e-3, x, 1e-3, Vec2::Zero());
    worst = std::max(worst, std::abs(plant.energy(x) - e0));
  }
  // Scale: the potential swings over ±(p4 + p5) ≈ 17.7 J.
  CHECK(worst / (plant.arm().p4() + plant.arm().p5()) < 1e-8);
}

TEST_CASE("plant: friction makes the energy of the unforced arm fall monotonically", "[plant]") {
  for (double smoothing : {0.0, 0.01}) {
    for (double gravity : {0.0, 9.81}) {
      CAPTURE(smoothing, gravity);
      PlantOptions o;
      o.friction.viscous = Vec2(0.05, 0.08);
      o.friction.coulomb = Vec2(0.02, 0.01);
      o.friction.smoothing = smoothing;
      const Plant plant(vertical_arm(gravity), o);
      Vec4 x = state(0.4, -0.9, 1.5, -1.0);
      const double e0 = plant.energy(x);
      double e = e0;
      int increases = 0;
      for (int k = 0; k < 5000; ++k) {
        x = plant.step(k * 1e-3, x, 1e-3, Vec2::Zero());
        const double next = plant.energy(x);
        // dE/dt = −q̇ᵀτ_f ≤ 0; allow only rounding (1e-12 of the energy scale) per step.
        if (next > e + 1e-12 * std::abs(e0)) ++increases;
        e = next;
      }
      CHECK(increases == 0);
      // And it does dissipate: at least 10 % of the energy above the lowest possible, −(p4 + p5).
      const double lowest = -(plant.arm().p4() + plant.arm().p5());
      CHECK(e - lowest < 0.9 * (e0 - lowest));
    }
  }
}

TEST_CASE("plant: friction torque is B q̇ + F_c sgn(q̇) and opposes motion", "[plant]") {
  FrictionParams f;
  f.viscous = Vec2(0.5, 0.25);
  f.coulomb = Vec2(0.1, 0.2);
  CHECK(friction_torque(f, 2.0, 0) == Approx(1.0 + 0.1));
  CHECK(friction_torque(f, -1.0, 1) == Approx(-0.25 - 0.2));
  CHECK(friction_torque(f, 0.0, 0) == 0.0);
  CHECK(friction_torque(f, 0.0, 1) == 0.0);
  f.smoothing = 0.1;
  CHECK(friction_torque(f, 0.1, 0) == Approx(0.05 + 0.1 * std::tanh(1.0)));
  for (double v : {-3.0, -0.01, 0.0, 1e-5, 2.0}) CHECK(v * friction_torque(f, v, 0) >= 0.0);
}

TEST_CASE("plant: constant and sinusoidal disturbances are the stated functions of time", "[plant]") {
  DisturbanceParams d;
  d.type = DisturbanceParams::Type::constant;
  d.torque = Vec2(0.3, -0.1);
  CHECK(Disturbance(d)(12.5) == d.torque);
  d.type = DisturbanceParams::Type::sinusoid;
  d.amplitude = Vec2(0.2, 0.4);
  d.frequency = 0.5;
  d.phase = Vec2(0.0, kPi / 2);
  const Disturbance s(d);
  CHECK(s(0.5)(0) == Approx(0.2 * std::sin(kPi / 2)));   // quarter period
  CHECK(s(0.0)(1) == Approx(0.4));                         // cos start
  CHECK(s(1.0)(1) == Approx(-0.4));                        // half a period later
}

TEST_CASE("plant: the random disturbance is seeded, band-limited and has the configured deviation", "[plant]") {
  DisturbanceParams d;
  d.type = DisturbanceParams::Type::random;
  d.std_dev = Vec2(0.3, 0.1);
  d.bandwidth = 2.0;
  d.components = 32;
  d.seed = 11;
  const Disturbance a(d), b(d);
  d.seed = 12;
  const Disturbance c(d);
  for (int j = 0; j < 2; ++j) {
    for (double f : a.frequencies(j)) CHECK((f > 0.0 && f <= 2.0));
  }
  double sum[2] = {0, 0}, sum_sq[2] = {0, 0};
  const int n = 400000;  // 0.0025 s steps over 1000 s ≫ 1/(frequency spacing)
  bool differs = false;
  for (int k = 0; k < n; ++k) {
    const double t = k * 0.0025;
    const Vec2 v = a(t);
    if (!(v == b(t))) FAIL("same seed, different torque");
    differs = differs || !(v == c(t));
    for (int j = 0; j < 2; ++j) {
      sum[j] += v(j);
      sum_sq[j] += v(j) * v(j);
    }
  }
  CHECK(differs);
  for (int j = 0; j < 2; ++j) {
    const double mean = sum[j] / n;
    const double sd = std::sqrt(sum_sq[j] / n - mean * mean);
    CAPTURE(j, mean, sd);
    // Time average of Σ sin²: σ² exactly as T → ∞; the cross terms of near frequencies decay as
    // 1/(T Δf), a few percent at T = 1000 s.
    CHECK(sd == Approx(d.std_dev(j)).epsilon(0.05));
    CHECK(std::abs(mean) < 0.05 * d.std_dev(j));
  }
}

namespace {

// The random torque straight from its definition, σ_j √(2/N) Σ_k sin(2π f_jk t + φ_jk).
Vec2 random_torque_by_definition(const Disturbance& d, const DisturbanceParams& p, double t) {
  Vec2 out;
  for (int j = 0; j < 2; ++j) {
    double sum = 0.0;
    for (std::size_t k = 0; k < d.frequencies(j).size(); ++k) {
      sum += std::sin(2.0 * kPi * d.frequencies(j)[k] * t + d.phases(j)[k]);
    }
    out(j) = p.std_dev(j) * std::sqrt(2.0 / p.components) * sum;
  }
  return out;
}

}  // namespace

TEST_CASE("plant: the random disturbance's recurrence stays on the direct sum over a long horizon", "[plant][slow]") {
  DisturbanceParams p;
  p.type = DisturbanceParams::Type::random;
  p.std_dev = Vec2(0.5, 0.2);
  p.bandwidth = 2.0;
  p.components = 32;
  p.seed = 3;
  const Disturbance d(p);
  // The times one simulation asks for: per step k the recorder's t = k·dt, RK4's t + dt/2
  // (twice) and t + dt, which need not equal the next k·dt to the last bit. 300 000 steps of
  // 1 ms are 300 s, longer than a 50-lap run.
  const double dt = 1e-3;
  double worst = 0.0;
  for (std::int64_t k = 0; k < 300000; ++k) {
    const double t = static_cast<double>(k) * dt;
    for (double ts : {t, t + dt / 2, t + dt / 2, t + dt}) {
      const Vec2 e = d(ts) - random_torque_by_definition(d, p, ts);
      worst = std::max(worst, e.cwiseAbs().maxCoeff());
    }
  }
  CAPTURE(worst);
  // The direct sum is itself only as exact as its arguments: θ = 2π f t + φ reaches 3800 rad at
  // 300 s, where one ulp is 4.5e-13 rad, so per component the two agree to ~1e-13 of the
  // amplitude σ√(2/N) = 0.125 N·m (measured worst: 2.6e-13 N·m over the 32 components). That is
  // far under the compare tolerance (rtol 1e-7, atol 1e-13 on torques of ~0.1 N·m).
  CHECK(worst < 1e-12);
  // Out of order, backwards, far ahead and repeated: each is the direct sum.
  for (double ts : {1e4, 5.0, 5.0, 5.0005, 4.9, 0.0, 123.456789, 123.456789 + 1e-12, 7.0}) {
    const Vec2 e = d(ts) - random_torque_by_definition(d, p, ts);
    CAPTURE(ts);
    CHECK(e.cwiseAbs().maxCoeff() < 1e-13);
  }
}

TEST_CASE("plant: the payload schedule carries the mass between pick-up and drop-off, wrapping through the lap start", "[plant]") {
  PayloadSchedule s;
  s.mass = 1.5;
  s.pick_at = 0.25;
  s.drop_at = 0.75;
  s.from_iteration = 3;
  CHECK_FALSE(s.carried(2, 500, 1000));  // before from_iteration
  CHECK_FALSE(s.carried(3, 249, 1000));
  CHECK(s.carried(3, 250, 1000));
  CHECK(s.carried(4, 749, 1000));
  CHECK_FALSE(s.carried(4, 750, 1000));
  s.pick_at = 0.9;  // wraps through the start of the lap
  s.drop_at = 0.1;
  CHECK(s.carried(5, 950, 1000));
  CHECK(s.carried(5, 50, 1000));
  CHECK_FALSE(s.carried(5, 500, 1000));

  PlantOptions o;
  o.payload_schedule = s;
  Plant plant(ArmParams{}, o);
  plant.set_lap_phase(5, 950, 1000);
  CHECK(plant.carrying());
  CHECK(plant.arm().p2() == Approx((0.6 + 1.5) * 1.0));
  CHECK(plant.carried_mass() == 1.5);
  plant.set_lap_phase(5, 500, 1000);
  CHECK(plant.arm().p2() == Approx(0.6));
  CHECK(plant.carried_mass() == 0.0);
}

TEST_CASE("plant: in a run saturation never lets the applied torque exceed its limit, and the time is recorded", "[plant]") {
  PlantOptions o;
  o.torque_limit = Vec2(0.05, 0.03);  // below what the square needs (~0.07 N·m RMS on joint 1)
  Plant plant(ArmParams{}, o);
  const SquareTask task(SquareTaskParams{}, ArmParams{});
  ComputedTorque ct(Arm(ArmParams{}), ComputedTorqueParams{5.0, true});
  SimulationOptions so;
  so.iterations = 1;
  so.recorder.trace_iterations = {1};
  so.recorder.trace_stride = 1;
  const SimulationResult r = simulate(plant, task, ct, so);
  REQUIRE_FALSE(r.status.diverged);
  const Table& t = r.trace;
  const std::size_t cmd[2] = {t.column("tau_1_Nm"), t.column("tau_2_Nm")};
  const std::size_t applied[2] = {t.column("tau_applied_1_Nm"), t.column("tau_applied_2_Nm")};
  std::int64_t saturated[2] = {0, 0};
  for (std::size_t row = 0; row < t.rows(); ++row) {
    for (int j = 0; j < 2; ++j) {
      const double c = t.at(row, cmd[j]), a = t.at(row, applied[j]);
      CHECK(std::abs(a) <= o.torque_limit(j));
      if (std::abs(c) > o.torque_limit(j)) {
        ++saturated[j];
        CHECK(a == std::copysign(o.torque_limit(j), c));
      } else {
        CHECK(a == c);
      }
    }
  }
  CHECK(saturated[0] > 0);
  const Table& it = r.iterations;
  CHECK(it.at(0, it.column("saturated_time_1_s")) == Approx(saturated[0] * 1e-3));
  CHECK(it.at(0, it.column("saturated_time_2_s")) == Approx(saturated[1] * 1e-3));
  CHECK(it.at(0, it.column("rms_tau_applied_1_Nm")) <= o.torque_limit(0));
}

TEST_CASE("plant: bad options are rejected with the field named", "[plant]") {
  PlantOptions o;
  o.friction.viscous = Vec2(-1.0, 0.0);
  CHECK_THROWS_WITH(Plant(ArmParams{}, o), Catch::Contains("friction.viscous"));
  o = PlantOptions{};
  o.torque_limit = Vec2(0.0, 1.0);
  CHECK_THROWS_WITH(Plant(ArmParams{}, o), Catch::Contains("torque_limit"));
  o = PlantOptions{};
  o.payload_schedule.mass = 1.0;
  o.payload_schedule.pick_at = 1.0;
  CHECK_THROWS_WITH(Plant(ArmParams{}, o), Catch::Contains("payload_schedule"));
  ArmParams bad;
  bad.gravity = -9.81;
  CHECK_THROWS_WITH(Arm(bad), Catch::Contains("gravity"));
}

// --- The same plant on a chain (issue 22 item 2): every option per joint ---

namespace {

std::unique_ptr<ArmDynamics> plant_test_ur5() {
  return UrdfArm::from_file(fdcmac::test::robot("ur5.urdf"), Eigen::Vector3d(0.0, 0.0, -9.81));
}

VecX plant_test_vec(std::initializer_list<double> v) {
  VecX out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out(i++) = x;
  return out;
}

// The plant on each arm kind for the tests written once for both: the thesis arm (horizontal)
// and the UR5 from its description (gravity), with per-joint values of each kind's size.
template <class Model>
struct PlantCase;

template <>
struct PlantCase<Arm> {
  static constexpr int kJoints = 2;
  static PlantOptions options() { return PlantOptions{}; }
  static Plant plant(const PlantOptions& o) { return Plant(ArmParams{}, o); }
  static Arm reference() { return Arm(ArmParams{}); }
  static Mat2 tool_jv(const Arm& /*arm*/, const Vec2& q) { return jacobian(ArmParams{}, q); }  // the plane's x, y rows
  static Vec2 noise_q_std() { return Vec2(1e-3, 2e-3); }
  static Vec2 noise_dq_std() { return Vec2(0.0, 5e-2); }
  static Vec2 torque_limit() { return Vec2(0.05, std::numeric_limits<double>::infinity()); }
  static Vec2 torque_in() { return Vec2(-0.07, 1e6); }
  static Vec2 torque_out() { return Vec2(-0.05, 1e6); }
  static Vec2 pose() { return Vec2(0.3, -1.0); }
  static Vec2 bias(const Arm& arm, const Vec2& q, const Vec2& dq) { return arm.bias_vector(q, dq); }  // V + G
};

template <>
struct PlantCase<ArmDynamics> {
  static constexpr int kJoints = 6;
  static PlantOptionsT<VecX> options() { return PlantOptionsT<VecX>().resized_to(6); }
  static PlantT<ArmDynamics> plant(const PlantOptionsT<VecX>& o) { return PlantT<ArmDynamics>(plant_test_ur5(), o); }
  static std::unique_ptr<ArmDynamics> reference() { return plant_test_ur5(); }
  static MatX tool_jv(const ArmDynamics& arm, const VecX& q) { return arm.jacobian(q).topRows(3); }  // the linear rows
  static VecX noise_q_std() { return plant_test_vec({1e-3, 2e-3, 0.0, 4e-3, 5e-3, 6e-3}); }
  static VecX noise_dq_std() { return plant_test_vec({0.01, 0.0, 0.03, 0.04, 0.05, 0.06}); }
  static VecX torque_limit() { return plant_test_vec({1.0, 2.0, 3.0, 150.0, 0.5, std::numeric_limits<double>::infinity()}); }
  static VecX torque_in() { return plant_test_vec({5.0, -5.0, 0.5, -200.0, 0.5, 1e6}); }
  static VecX torque_out() { return plant_test_vec({1.0, -2.0, 0.5, -150.0, 0.5, 1e6}); }
  static VecX pose() { return plant_test_vec({0.3, -1.0, 1.4, -0.2, 0.6, -0.9}); }
  static VecX bias(const ArmDynamics& arm, const VecX& q, const VecX& dq) { return arm.bias(q, dq); }
};

const Arm& model_of(const Arm& arm) { return arm; }
const ArmDynamics& model_of(const std::unique_ptr<ArmDynamics>& arm) { return *arm; }

// Six joints' values, of which the arm takes its first n (the two-link arm the first two).
template <class Model>
ArmVec<Model> first_joints(std::initializer_list<double> v) {
  return ArmVec<Model>(plant_test_vec(v).head(PlantCase<Model>::kJoints));
}

}  // namespace

TEMPLATE_TEST_CASE("plant: friction and a constant disturbance enter as M q̈ = τ − τ_f + d − V − G", "[plant]", Arm, ArmDynamics) {
  using Case = PlantCase<TestType>;
  using Vec = ArmVec<TestType>;
  constexpr int n = Case::kJoints;
  const auto first = &first_joints<TestType>;
  auto o = Case::options();
  o.friction.viscous = first({0.1, 0.2, 0.3, 0.4, 0.5, 0.6});
  o.friction.coulomb = first({0.5, 0.4, 0.3, 0.2, 0.1, 0.05});
  o.disturbance.type = DisturbanceType::constant;
  o.disturbance.torque = first({1.0, -2.0, 0.5, 0.0, 0.25, -0.125});
  const auto plant = Case::plant(o);
  const auto held = Case::reference();
  const TestType& reference = model_of(held);
  const Vec q = first({0.1, -1.2, 1.0, -0.4, 0.8, 0.3});
  const Vec dq = first({0.5, -0.3, 0.0, 0.7, -1.1, 0.2});
  const Vec tau = first({3.0, -20.0, 5.0, 1.0, -0.5, 0.1});
  ArmState<TestType> x = zero_joints<ArmState<TestType>>(2 * n);
  x << q, dq;
  // τ_f in closed form (the exact sign; q̇_3 = 0 has none).
  const Vec tau_f = first({0.1 * 0.5 + 0.5, 0.2 * -0.3 - 0.4, 0.0, 0.4 * 0.7 + 0.2, 0.5 * -1.1 - 0.1, 0.6 * 0.2 + 0.05});
  const VecX expected = MatX(reference.mass_matrix(q)).ldlt().solve(VecX(tau - tau_f + o.disturbance.torque - Case::bias(reference, q, dq)));
  const ArmState<TestType> dx = plant.state_derivative(0.3, x, tau);
  CHECK(dx.head(n) == dq);
  CAPTURE(dx.tail(n).transpose(), expected.transpose());
  CHECK((VecX(dx.tail(n)) - expected).cwiseAbs().maxCoeff() <= 1e-9 * (1.0 + expected.cwiseAbs().maxCoeff()));
  // A step in place is the step.
  ArmState<TestType> y = x;
  plant.step_in_place(0.3, y, 1e-3, tau);
  CHECK(y == plant.step(0.3, x, 1e-3, tau));
}

TEMPLATE_TEST_CASE("plant: a random disturbance of zero deviation is +0 and adds nothing, whatever its seed", "[plant]", Arm, ArmDynamics) {
  // σ_j √(2/N) Σ_k sin θ_k with σ_j = 0 is ±0, the sign that of the seed's sum: the torque is +0
  // instead, so the run is the same for every seed (batch.hpp runs such replicates once), and the
  // same as a constant disturbance of 0 (both add 0 to the torque of each RK4 stage).
  using Case = PlantCase<TestType>;
  using Vec = ArmVec<TestType>;
  constexpr int n = Case::kJoints;
  const auto first = &first_joints<TestType>;
  auto o = Case::options();
  o.friction.viscous = first({0.01, 0.01, 0.01, 0.005, 0.005, 0.005});  // small enough for the wrist's
  o.friction.coulomb = first({0.002, 0.002, 0.002, 0.001, 0.001, 0.001});  // inertia at dt = 1 ms
  o.friction.smoothing = 0.1;
  auto zero_constant = o;
  zero_constant.disturbance.type = DisturbanceType::constant;
  o.disturbance.type = DisturbanceType::random;
  o.disturbance.seed = 3;
  auto other_seed = o;
  other_seed.disturbance.seed = 4;
  const auto a = Case::plant(o), b = Case::plant(other_seed), c = Case::plant(zero_constant);
  ArmState<TestType> x = zero_joints<ArmState<TestType>>(2 * n);
  x << first({0.1, -1.2, 1.0, -0.4, 0.8, 0.3}), first({0.5, -0.3, 0.0, 0.7, -1.1, 0.2});
  ArmState<TestType> y = x, z = x;
  const Vec tau = first({0.3, -0.2, 0.1, 0.05, -0.05, 0.01});
  const double dt = 0.001;
  for (int k = 0; k < 200; ++k) {
    const double t = k * dt;
    for (const double ts : {t, t + 0.5 * dt}) {
      const Vec d = a.disturbance(ts);
      for (Eigen::Index j = 0; j < n; ++j) CHECK((d(j) == 0.0 && !std::signbit(d(j))));
    }
    x = a.step(t, x, dt, tau);
    y = b.step(t, y, dt, tau);
    z = c.step(t, z, dt, tau);
  }
  CAPTURE(x.transpose(), y.transpose());
  REQUIRE(x.allFinite());
  CHECK((x.array() == y.array()).all());
  CHECK((x.array() == z.array()).all());
}

TEMPLATE_TEST_CASE("plant: the torque limit clamps each joint to its own limit", "[plant]", Arm, ArmDynamics) {
  using Case = PlantCase<TestType>;
  auto o = Case::options();
  o.torque_limit = Case::torque_limit();
  const auto plant = Case::plant(o);
  CHECK(plant.options().saturates());
  const ArmVec<TestType> clipped = plant.saturate(Case::torque_in());
  CHECK(clipped == Case::torque_out());
}

TEMPLATE_TEST_CASE("plant: sensor noise is seeded Gaussian with each joint's deviation", "[plant]", Arm, ArmDynamics) {
  using Case = PlantCase<TestType>;
  using Vec = ArmVec<TestType>;
  constexpr int n = Case::kJoints;
  auto o = Case::options();
  o.sensor_noise.q_std = Case::noise_q_std();
  o.sensor_noise.dq_std = Case::noise_dq_std();
  o.sensor_noise.seed = 5;
  auto plant = Case::plant(o);
  auto again = Case::plant(o);
  const Vec q = Vec::LinSpaced(n, 1.0, -1.0), dq = Vec::LinSpaced(n, 0.2, 0.3);  // two joints: (1, −1), (0.2, 0.3)
  Vec qm = q, dqm = dq, qa = q, dqa = dq;
  constexpr int kDraws = 100000;
  VecX sum = VecX::Zero(2 * n), sum_sq = VecX::Zero(2 * n);
  for (int i = 0; i < kDraws; ++i) {
    plant.measure(q, dq, qm, dqm);
    again.measure(q, dq, qa, dqa);
    REQUIRE(qm == qa);  // the same seed, the same sequence
    REQUIRE(dqm == dqa);
    VecX e(2 * n);
    e << qm - q, dqm - dq;
    sum += e;
    sum_sq += e.cwiseAbs2();
  }
  VecX stds(2 * n);
  stds << o.sensor_noise.q_std, o.sensor_noise.dq_std;
  for (Eigen::Index j = 0; j < 2 * n; ++j) {
    CAPTURE(j);
    const double mean = sum(j) / kDraws;
    const double sd = std::sqrt(sum_sq(j) / kDraws - mean * mean);
    if (stds(j) == 0.0) {
      CHECK(sd == 0.0);
      CHECK(mean == 0.0);
      continue;
    }
    // Standard error of the mean σ/√N ≈ 0.0032σ: 4 of them; of the deviation σ/√(2N) ≈ 0.22 %: 1 %.
    CHECK(std::abs(mean) <= 4.0 * stds(j) / std::sqrt(double(kDraws)));
    CHECK(sd == Approx(stds(j)).epsilon(0.01).margin(0.0));
  }
}

TEMPLATE_TEST_CASE("plant: the scheduled payload's mass is in M while carried (ΔM = m J_vᵀ J_v)", "[plant]", Arm, ArmDynamics) {
  using Case = PlantCase<TestType>;
  auto o = Case::options();
  o.payload_schedule.mass = 2.5;
  o.payload_schedule.pick_at = 0.25;
  o.payload_schedule.drop_at = 0.75;
  o.payload_schedule.from_iteration = 2;
  auto plant = Case::plant(o);
  const auto held = Case::reference();
  const TestType& reference = model_of(held);
  const ArmVec<TestType> q = Case::pose();
  plant.set_lap_phase(1, 50, 100);  // before from_iteration
  CHECK_FALSE(plant.carrying());
  plant.set_lap_phase(2, 10, 100);
  CHECK_FALSE(plant.carrying());
  plant.set_lap_phase(2, 50, 100);
  REQUIRE(plant.carrying());
  CHECK(plant.carried_mass() == 2.5);
  // A point mass m at the tool frame's origin adds m J_vᵀ J_v, J_v the Jacobian's linear rows
  // (the two-link arm's m2 is a point mass at the tool: m2 += m is the same mass).
  const MatX jv = Case::tool_jv(reference, q);
  const MatX expected = 2.5 * jv.transpose() * jv;
  const MatX added = plant.arm().mass_matrix(q) - reference.mass_matrix(q);
  CAPTURE(added, expected);
  CHECK((added - expected).cwiseAbs().maxCoeff() <= 1e-9);
  plant.set_lap_phase(2, 80, 100);
  CHECK_FALSE(plant.carrying());
  CHECK((plant.arm().mass_matrix(q) - reference.mass_matrix(q)).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("plant on a chain: the random disturbance has each joint's deviation, and joints 1 and 2 are the two-link draws", "[plant]") {
  DisturbanceParamsT<VecX> p;
  p.type = DisturbanceType::random;
  p.std_dev = plant_test_vec({0.5, 1.0, 2.0});
  p.torque = p.amplitude = p.phase = VecX::Zero(3);
  p.bandwidth = 4.0;
  p.components = 16;
  p.seed = 5;
  const DisturbanceT<VecX> chain(p);
  DisturbanceParams two;
  two.type = DisturbanceType::random;
  two.std_dev = Vec2(0.5, 1.0);
  two.bandwidth = 4.0;
  two.components = 16;
  two.seed = 5;
  const Disturbance closed(two);
  for (int j = 0; j < 2; ++j) {
    CHECK(chain.frequencies(j) == closed.frequencies(j));
    CHECK(chain.phases(j) == closed.phases(j));
  }
  // Time-averaged variance σ_j² (each of the N terms contributes ½·2/N) over 2000 s.
  VecX sum_sq = VecX::Zero(3);
  constexpr int kSamples = 200000;
  for (int i = 0; i < kSamples; ++i) {
    const double t = 0.01 * i;
    const VecX d = chain(t);
    sum_sq += d.cwiseAbs2();
    if (i % 997 == 0) CHECK((d.head(2) - closed(t)).cwiseAbs().maxCoeff() <= 1e-11);  // the same sum, rounding apart
  }
  for (int j = 0; j < 3; ++j) {
    CAPTURE(j);
    CHECK(std::sqrt(sum_sq(j) / kSamples) == Approx(p.std_dev(j)).epsilon(0.05));
  }
}

TEST_CASE("plant on a chain: the disturbance added in place is d(t), bit for bit, for every type", "[plant]") {
  // add_to (the RK4 stages' form, no allocation) against operator() (the definition's tests
  // above), over RK4's times t, t + h/2 twice, t + h and the recorder's t again, for 50 steps:
  // the random torque's memo and phasor rotations take the same path either way.
  for (const DisturbanceType type : {DisturbanceType::none, DisturbanceType::constant, DisturbanceType::sinusoid, DisturbanceType::random}) {
    CAPTURE(static_cast<int>(type));
    DisturbanceParamsT<VecX> p;
    p.type = type;
    p.std_dev = plant_test_vec({0.5, 1.0, 2.0});
    p.torque = plant_test_vec({0.3, -0.2, 0.1});
    p.amplitude = plant_test_vec({1.0, 0.5, 0.25});
    p.phase = plant_test_vec({0.0, 1.0, 2.0});
    p.frequency = 1.5;
    p.bandwidth = 4.0;
    p.components = 16;
    p.seed = 7;
    const DisturbanceT<VecX> by_value(p), in_place(p);
    const VecX tau0 = plant_test_vec({1.0, -2.0, 3.0});
    const double h = 0.001;
    for (int i = 0; i < 50; ++i) {
      const double t = i * h;
      for (const double ts : {t, t + 0.5 * h, t + 0.5 * h, t + h, t}) {
        VecX tau = tau0;
        in_place.add_to(ts, tau);
        const VecX expected = tau0 + by_value(ts);
        CHECK((tau.array() == expected.array()).all());
      }
    }
  }
}

TEST_CASE("plant on a chain: options of the wrong joint count are refused, naming both counts", "[plant]") {
  PlantOptionsT<VecX> o;  // two joints
  o.torque_limit = plant_test_vec({1.0, 2.0});
  CHECK_THROWS_WITH(PlantT<ArmDynamics>(plant_test_ur5(), o), Catch::Matchers::Contains("the options have 2 joints, the arm has 6"));
  PlantOptionsT<VecX> short_noise = PlantOptionsT<VecX>().resized_to(6);
  short_noise.sensor_noise.q_std = plant_test_vec({1.0, 2.0});
  CHECK_THROWS_WITH(PlantT<ArmDynamics>(plant_test_ur5(), short_noise), Catch::Matchers::Contains("sensor_noise.q_std has 2 entries, the arm 6 joints"));
}
