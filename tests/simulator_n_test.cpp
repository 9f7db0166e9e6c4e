// Tests for the n-joint pipeline (sim/simulator_n, RecorderN, model/plant_n,
// control/computed_torque, control/pd_controller on n joints): computed torque with the exact model tracks to
// micrometres on the three-link and the six-joint arm, PD with gravity compensation regulates
// the UR5, the tables' columns per joint, divergence as a result, the checks.
#include "fdcmac/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <catch2/catch.hpp>

#include "robot_files.hpp"

#include "fdcmac/control/computed_torque.hpp"
#include "fdcmac/control/pd_controller.hpp"
#include "fdcmac/model/two_link_dynamics.hpp"
#include "fdcmac/model/urdf_arm.hpp"
#include "fdcmac/task/joint_task.hpp"

using Catch::Matchers::Contains;
using fdcmac::ComputedTorqueN;
using fdcmac::ComputedTorqueNParams;
using fdcmac::ControlInputN;
using fdcmac::ControllerN;
using fdcmac::JointTask;
using fdcmac::MinJerkCycle;
using fdcmac::PdN;
using fdcmac::PdNParams;
using fdcmac::PlantN;
using fdcmac::SimulationOptions;
using fdcmac::SimulationResult;
using fdcmac::Table;
using fdcmac::UrdfArm;
using fdcmac::VecX;

using fdcmac::test::robot;

namespace {


double column_max(const Table& t, const std::string& name) {
  const auto it = std::find(t.columns.begin(), t.columns.end(), name);
  REQUIRE(it != t.columns.end());
  const std::size_t c = static_cast<std::size_t>(it - t.columns.begin());
  double m = 0.0;
  for (std::size_t r = 0; r < t.rows(); ++r) m = std::max(m, t.at(r, c));
  return m;
}

// Every joint moves between two angles and back in one lap (min-jerk, a dwell at each end).
JointTask swing(const VecX& from, const VecX& to, double lap_time) {
  std::vector<fdcmac::JointSignal> joints;
  for (Eigen::Index i = 0; i < from.size(); ++i) joints.emplace_back(MinJerkCycle{{from(i), to(i)}, 0.2 * lap_time / 2});
  return JointTask(lap_time, std::move(joints));
}

// Computed torque with the plant's own model, kp = ωn², kv = 2ωn (critically damped, ωn = 20 rad/s).
// The zero-order hold is the only error source: τ is held over dt while q̈d moves on, a
// disturbance of about jerk·dt/2 in ë + kv ė + kp e = 0, so e ≈ jerk·dt / (2 kp).
SimulationResult run_ct(const std::string& file, const Eigen::Vector3d& g, const JointTask& task, int laps, double dt) {
  PlantN plant(UrdfArm::from_file(file, g));
  const int n = plant.joints();
  ComputedTorqueN ct(UrdfArm::from_file(file, g), ComputedTorqueNParams{VecX::Constant(n, 400.0), VecX::Constant(n, 40.0), true});
  SimulationOptions o;
  o.dt = dt;
  o.iterations = laps;
  o.recorder.trace_iterations = {laps};
  return simulate_n(plant, task, ct, o);
}

}  // namespace

TEST_CASE("ComputedTorqueN with the exact model tracks the three-link arm to micrometres", "[simulator_n]") {
  VecX a(3), b(3);
  a << 0.3, -0.8, 0.5;
  b << 1.2, -1.6, 1.1;
  const SimulationResult r = run_ct(robot("three_link_planar.urdf"), {0.0, -9.81, 0.0}, swing(a, b, 4.0), 2, 1e-3);
  REQUIRE_FALSE(r.status.diverged);
  REQUIRE(r.iterations.rows() == 2);
  CHECK(r.plant_steps == 8000);
  CHECK(r.control_steps == 8000);
  // Micrometres (measured 12 µm at 1 ms), and halving dt halves the error: the zero-order hold
  // is all that separates the law from the ideal loop.
  const double coarse = column_max(r.iterations, "max_pos_err_m");
  const SimulationResult half = run_ct(robot("three_link_planar.urdf"), {0.0, -9.81, 0.0}, swing(a, b, 4.0), 2, 0.5e-3);
  const double fine = column_max(half.iterations, "max_pos_err_m");
  CAPTURE(coarse, fine);
  CHECK(coarse < 2e-5);
  CHECK(fine / coarse == Approx(0.5).margin(0.05));
  CHECK(column_max(r.iterations, "rms_q_err_3_rad") < 2e-5);
  CHECK(column_max(r.iterations, "max_tau_1_Nm") > 1.0);  // it did move the arm against gravity
  // The trace: every 10th step of the traced lap, the tool in three axes.
  CHECK(r.trace.rows() == 400);
  for (const char* c : {"q_3_rad", "ddq_des_3_rad_s2", "tau_3_Nm", "z_m", "z_des_m", "pos_err_m"}) {
    CAPTURE(c);
    CHECK(std::find(r.trace.columns.begin(), r.trace.columns.end(), c) != r.trace.columns.end());
  }
}

TEST_CASE("ComputedTorqueN with the exact model tracks the UR5 to micrometres", "[simulator_n]") {
  VecX a(6), b(6);
  a << 0.0, -1.2, 1.0, -1.4, -1.57, 0.0;
  b << 0.8, -1.6, 1.6, -0.9, -1.0, 0.6;
  const SimulationResult r = run_ct(robot("ur5.urdf"), {0.0, 0.0, -9.81}, swing(a, b, 4.0), 1, 1e-3);
  REQUIRE_FALSE(r.status.diverged);
  const double coarse = column_max(r.iterations, "max_pos_err_m");  // measured 8 µm
  const SimulationResult half = run_ct(robot("ur5.urdf"), {0.0, 0.0, -9.81}, swing(a, b, 4.0), 1, 0.5e-3);
  const double fine = column_max(half.iterations, "max_pos_err_m");
  CAPTURE(coarse, fine);
  CHECK(coarse < 2e-5);
  CHECK(fine / coarse == Approx(0.5).margin(0.05));
  CHECK(column_max(r.iterations, "rms_q_err_6_rad") < 5e-5);
}

TEST_CASE("ComputedTorqueN reduces to the two-link law on the closed form", "[simulator_n]") {
  // Against the law written out for two joints with the closed-form arm (model/arm.hpp).
  const fdcmac::ArmParams p{0.6, 0.9, 1.0, 0.8, 9.81};
  const fdcmac::Arm arm(p);
  ComputedTorqueN ct(std::make_unique<fdcmac::TwoLinkDynamics>(p), ComputedTorqueNParams{VecX::Constant(2, 3.0), VecX::Constant(2, 5.0), true});
  ControlInputN in;
  in.q = fdcmac::Vec2(0.4, -1.0);
  in.dq = fdcmac::Vec2(0.3, 0.2);
  in.ref.q = fdcmac::Vec2(0.5, -1.1);
  in.ref.dq = fdcmac::Vec2(0.1, 0.0);
  in.ref.ddq = fdcmac::Vec2(-0.7, 0.4);
  const fdcmac::Vec2 q = in.q, dq = in.dq;
  const fdcmac::Vec2 a = fdcmac::Vec2(in.ref.ddq) - 5.0 * (dq - fdcmac::Vec2(in.ref.dq)) - 3.0 * (q - fdcmac::Vec2(in.ref.q));
  const fdcmac::Vec2 expected = arm.mass_matrix(q) * a + arm.coriolis_vector(q, dq) + arm.gravity_vector(q);
  const VecX tau = ct.compute(in);
  CHECK(std::abs(tau(0) - expected(0)) <= 1e-12 * std::abs(expected(0)));
  CHECK(std::abs(tau(1) - expected(1)) <= 1e-12 * std::abs(expected(1)));
}

TEST_CASE("PdN with gravity compensation holds the UR5 at a pose", "[simulator_n]") {
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  PlantN plant(UrdfArm::from_file(robot("ur5.urdf"), g));
  VecX q0(6), q1(6);
  q0 << 0.0, -1.2, 1.0, -1.4, -1.57, 0.0;
  q1 << 0.2, -1.0, 0.8, -1.2, -1.4, 0.2;
  // Move and rest for the second half of each half-lap: with the exact Ĝ and Kp, Kv > 0 the
  // error decays to zero at rest (Takegaki–Arimoto).
  const JointTask task = swing(q0, q1, 8.0);
  // Gains per joint from the arm's own inertia at q0, ωn = 10 rad/s: uniform gains would make
  // the light wrist joints (M_ii ≈ 0.002 kg·m²) too stiff for RK4 at 1 ms.
  const VecX m = plant.arm().mass_matrix(q0).diagonal();
  PdN pd(UrdfArm::from_file(robot("ur5.urdf"), g), PdNParams{100.0 * m, 20.0 * m, true});
  SimulationOptions o;
  o.iterations = 1;
  o.recorder.trace_iterations = {1};
  const SimulationResult r = simulate_n(plant, task, pd, o);
  REQUIRE_FALSE(r.status.diverged);
  // PD does not cancel V: an error while moving, much less than the move, none left at rest.
  const double moving = column_max(r.iterations, "max_pos_err_m");
  CHECK(moving < 0.05);
  const auto it = std::find(r.trace.columns.begin(), r.trace.columns.end(), "pos_err_m");
  const std::size_t c = static_cast<std::size_t>(it - r.trace.columns.begin());
  CHECK(r.trace.at(r.trace.rows() - 1, c) < 1e-4 * std::max(moving, 1e-3) + 1e-6);
}

TEST_CASE("simulate_n records a divergence and checks the joint count", "[simulator_n]") {
  struct Nan final : ControllerN {
    VecX compute(const ControlInputN& in) override {
      return in.t < 0.5 ? VecX::Zero(in.q.size()) : VecX::Constant(in.q.size(), std::numeric_limits<double>::quiet_NaN());
    }
  };
  PlantN plant(UrdfArm::from_file(robot("three_link_planar.urdf"), Eigen::Vector3d::Zero()));
  Nan nan;
  SimulationOptions o;
  o.iterations = 3;
  VecX a = VecX::Zero(3), b = VecX::Constant(3, 0.5);
  const SimulationResult r = simulate_n(plant, swing(a, b, 1.0), nan, o);
  CHECK(r.status.diverged);
  CHECK(r.status.iteration == 1);
  CHECK(r.status.reason == "non-finite torque");
  CHECK(r.status.t == Approx(0.5));
  CHECK(r.iterations.rows() == 1);  // the partial lap keeps its row
  CHECK_THROWS_WITH(simulate_n(plant, swing(VecX::Zero(2), VecX::Ones(2), 1.0), nan, o),
                    Contains("the task has 2 joint references") && Contains("has 3 joints"));
  CHECK_THROWS_WITH(ComputedTorqueN(UrdfArm::from_file(robot("three_link_planar.urdf"), Eigen::Vector3d::Zero()),
                                    ComputedTorqueNParams{VecX::Ones(2), VecX::Ones(3), true}),
                    Contains("kp has 2 entries, the arm has 3 joints"));
  CHECK_THROWS_WITH(PdN(UrdfArm::from_file(robot("three_link_planar.urdf"), Eigen::Vector3d::Zero()),
                        PdNParams{VecX::Ones(3), VecX::Constant(3, -1.0), true}),
                    Contains("kv of joint 1 must be finite and > 0"));
}
