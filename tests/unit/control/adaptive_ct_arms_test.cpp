// Tests for AdaptiveComputedTorqueT (control/adaptive_computed_torque) on both model types: at
// θ̂ = θ and Γ = 0 the torque is M u + F q̇ + G of the closed form on both (u = q̈d − k e2 − k e1);
// on two_link.urdf the chain law's torque is the closed-form law's at any common model; on a
// chain the update is θ̂ − Tc Γ Wᵀ M⁻¹ E1 with M from the arm (not from the law's M̂); on the UR5
// with the exact θ̂ it is the computed torque law and E1 = 0 moves nothing; with a payload the
// model does not know, the error falls lap by lap and the estimated mass moves toward the truth.
#include "fdcmac/control/adaptive_computed_torque.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "controller_columns.hpp"
#include "robot_files.hpp"
#include "test_util.hpp"
#include "two_link_models.hpp"

#include "fdcmac/model/arm_regressor.hpp"
#include "fdcmac/model/arm_regressor_chain.hpp"
#include "fdcmac/model/plant.hpp"
#include "fdcmac/sim/simulator.hpp"
#include "fdcmac/task/joint_task.hpp"

using fdcmac::AdaptiveComputedTorqueT;
using fdcmac::ArmDynamics;
using fdcmac::ControlInputT;
using fdcmac::UrdfArm;
using fdcmac::VecX;
using fdcmac::test::robot;

namespace {

using ChainAct = AdaptiveComputedTorqueT<ArmDynamics>;
using ChainActParams = fdcmac::AdaptiveComputedTorqueParamsT<ArmDynamics>;

// k = 2, ψ = 1, Γ = 0 (θ̂ stays θ), on either model type.
fdcmac::AdaptiveComputedTorqueParams frozen_act_params(const fdcmac::Arm& /*model*/) {
  return fdcmac::AdaptiveComputedTorqueParams{{{0, 0, 0, 0, 0}, 0.2, 1e-3}, 2.0, 1.0, true};
}
ChainActParams frozen_act_params(const ArmDynamics& model) {
  return ChainActParams{{VecX::Zero(fdcmac::ChainRegressor(model).parameters()), 1e-3}, 2.0, 1.0, true};
}

// The chain law on `model`'s own regressor, θ̂(0) = θ of `model`, Γ = gamma for every parameter.
ChainAct act_on(const UrdfArm& model, double gain, double psi, double gamma, double tc = 1e-3) {
  fdcmac::ChainRegressor y(model);
  VecX theta0 = y.parameters_of_arm();
  const int p = y.parameters();
  return ChainAct(std::move(y), std::move(theta0), ChainActParams{{VecX::Constant(p, gamma), tc}, gain, psi, true});
}

double act_column(const fdcmac::Table& t, const std::string& name, std::size_t row) {
  const auto it = std::find(t.columns.begin(), t.columns.end(), name);
  REQUIRE(it != t.columns.end());
  return t.at(row, static_cast<std::size_t>(it - t.columns.begin()));
}

}  // namespace

TEMPLATE_TEST_CASE("adaptive_ct: at θ̂ = θ the torque is M u + F q̇ + G of the closed form", "[adaptive_ct][adaptive_ct_arms]",
                   fdcmac::Arm, fdcmac::ArmDynamics) {
  using Model = fdcmac::test::TwoLinkModel<TestType>;
  const auto model = Model::make(9.81);
  const TestType& m = Model::ref(model);
  AdaptiveComputedTorqueT<TestType> law(m, frozen_act_params(m));
  const fdcmac::Arm arm(fdcmac::ArmParams{0.6, 0.6, 1.0, 1.0, 9.81});
  fdcmac::Vec2 q(0.4, -1.0), dq(0.3, 0.2);
  for (int step = 0; step < 3; ++step) {  // Γ = 0: every step, not only the first
    const fdcmac::Vec2 qd = q + fdcmac::Vec2(0.1, -0.05), dqd(0.1, 0.0), ddqd(-0.7, 0.4);
    const auto tau = law.compute(fdcmac::test::two_link_input<TestType>(q, dq, qd, dqd, ddqd));
    const fdcmac::Vec2 u = ddqd - 2.0 * (dq - dqd) - 2.0 * (q - qd);
    const fdcmac::Vec2 expected = arm.mass_matrix(q) * u + arm.coriolis_matrix(q, dq) * dq + arm.gravity_vector(q);
    CAPTURE(step);
    CHECK(tau(0) == Approx(expected(0)).epsilon(1e-12));
    CHECK(tau(1) == Approx(expected(1)).epsilon(1e-12));
    q += 1e-3 * dq;
    dq += fdcmac::Vec2(1e-3, -2e-3);
  }
  CHECK(law.fault() == std::nullopt);
}

TEST_CASE("adaptive_ct on two_link.urdf gives the closed-form law's torque at another common model", "[adaptive_ct][adaptive_ct_arms]") {
  // A model heavier than the arm by 0.5 kg at the tool: m2 = 1.1 kg in the closed form (SPEC §1),
  // a point mass at the tool frame of two_link.urdf; θ̂(0) from that model in both laws.
  const auto urdf = UrdfArm::from_file(robot("two_link.urdf"), Eigen::Vector3d(0.0, -9.81, 0.0));
  const std::unique_ptr<ArmDynamics> heavy = urdf->with_payload(0.5);
  ChainAct chain(*heavy, frozen_act_params(*heavy));
  fdcmac::AdaptiveComputedTorque closed(fdcmac::Arm(fdcmac::ArmParams{0.6, 1.1, 1.0, 1.0, 9.81}),
                                        frozen_act_params(fdcmac::Arm(fdcmac::ArmParams{})));
  fdcmac::Vec2 q(1.1, -0.6), dq(-0.4, 0.9);
  for (int step = 0; step < 3; ++step) {
    const fdcmac::Vec2 qd = q - fdcmac::Vec2(0.03, 0.02), dqd = dq + fdcmac::Vec2(0.2, -0.1), ddqd(0.5, 1.5);
    const VecX tau = chain.compute(fdcmac::test::two_link_input<ArmDynamics>(q, dq, qd, dqd, ddqd));
    const fdcmac::Vec2 expected = closed.compute(fdcmac::test::two_link_input<fdcmac::Arm>(q, dq, qd, dqd, ddqd));
    CAPTURE(step);
    CHECK(tau(0) == Approx(expected(0)).epsilon(1e-12));
    CHECK(tau(1) == Approx(expected(1)).epsilon(1e-12));
    q += 1e-3 * dq;
  }
}

TEST_CASE("adaptive_ct on a chain: the update by hand on the second step", "[adaptive_ct][adaptive_ct_arms]") {
  const auto arm = UrdfArm::from_file(robot("three_link_planar.urdf"), Eigen::Vector3d(0.0, -9.81, 0.0));
  const double k = 2.0, psi = 0.5, tc = 1e-3, gamma = 3.0;
  ChainAct law = act_on(*arm, k, psi, gamma, tc);
  const VecX theta0 = law.estimate();
  ControlInputT<ArmDynamics> a;
  a.q = Eigen::Vector3d(0.3, -0.8, 0.5);
  a.dq = Eigen::Vector3d(0.2, 0.1, -0.3);
  a.ref.q = a.q;
  a.ref.dq = a.dq;
  a.ref.ddq = Eigen::Vector3d::Zero();
  law.compute(a);
  CHECK(law.estimate() == theta0);  // no q̈ estimate on the first step
  ControlInputT<ArmDynamics> b = a;
  b.dq = a.dq + Eigen::Vector3d(0.001, -0.0015, 0.0005);
  b.ref.q = b.q - Eigen::Vector3d(0.02, -0.01, 0.015);
  b.ref.dq = b.dq - Eigen::Vector3d(-0.05, 0.04, 0.01);
  law.compute(b);
  const VecX E1 = Eigen::Vector3d(-0.05, 0.04, 0.01) + psi * Eigen::Vector3d(0.02, -0.01, 0.015);
  const VecX ddq = (b.dq - a.dq) / tc;
  const fdcmac::ChainRegressor y(*arm);
  // M⁻¹ E1 with the arm's own M (composite rigid bodies), independent of the law's M̂ from Y.
  const VecX minv_e1 = arm->mass_matrix(b.q).llt().solve(E1);
  const VecX expected = theta0 - tc * gamma * (y(b.q, b.dq, b.dq, ddq).transpose() * minv_e1);
  CHECK((law.estimate() - expected).cwiseAbs().maxCoeff() < 1e-12 * (1.0 + expected.cwiseAbs().maxCoeff()));
  CHECK((law.estimate() - theta0).cwiseAbs().maxCoeff() > 1e-6);  // it did move
  CHECK_THROWS_AS(act_on(*arm, k, k, gamma), std::invalid_argument);  // ψ = k: not SPR
}

TEST_CASE("adaptive_ct on the UR5 with the exact θ̂ is computed torque, and E1 = 0 moves nothing", "[adaptive_ct][adaptive_ct_arms]") {
  const auto arm = UrdfArm::from_file(robot("ur5.urdf"), Eigen::Vector3d(0.0, 0.0, -9.81));
  const int n = arm->joints();
  const double k = 4.0;
  ChainAct law = act_on(*arm, k, 1.0, 10.0);
  const VecX theta0 = law.estimate();
  ControlInputT<ArmDynamics> in;
  in.q = VecX::LinSpaced(n, 0.3, -0.9);
  in.dq = VecX::LinSpaced(n, -0.4, 0.6);
  in.ref.q = in.q + VecX::LinSpaced(n, 0.01, -0.02);
  in.ref.dq = in.dq + VecX::LinSpaced(n, -0.03, 0.05);
  in.ref.ddq = VecX::LinSpaced(n, 1.0, -0.5);
  const VecX tau = law.compute(in);
  const VecX u = in.ref.ddq - k * (in.dq - in.ref.dq) - k * (in.q - in.ref.q);
  const VecX expected = arm->inverse_dynamics(in.q, in.dq, u);  // one RNE pass: M u + V + G
  CHECK((tau - expected).cwiseAbs().maxCoeff() < 1e-10 * (1.0 + expected.cwiseAbs().maxCoeff()));
  // Zero tracking error on the second step: E1 = 0, so θ̂ stays exactly θ while q̈ is estimated.
  ControlInputT<ArmDynamics> exact = in;
  exact.dq = in.dq + VecX::Constant(n, 1e-3);
  exact.ref.q = exact.q;
  exact.ref.dq = exact.dq;
  law.compute(exact);
  CHECK(law.estimate() == theta0);
  CHECK(law.fault() == std::nullopt);
  // Columns: θ̂ named by the regressor, E1 and the q̈ estimate per joint, no projection column.
  const fdcmac::test::ColumnRow trace = fdcmac::test::column_row([&](fdcmac::ColumnSink& out) { law.trace_columns(out); });
  const std::size_t p = static_cast<std::size_t>(theta0.size());
  REQUIRE(trace.names.size() == p + 2 * static_cast<std::size_t>(n));
  CHECK(trace.names[0] == arm->segments()[0].link + "_m_hat_kg");
  CHECK(trace.names[p] == "E1_1_rad_s");
  CHECK(trace.names[p + 5] == "E1_6_rad_s");
  CHECK(trace.names[p + 6] == "ddq_est_1_rad_s2");
  CHECK(trace.values[p + 6] == Approx(1.0).epsilon(1e-9));  // (q̇_k − q̇_{k−1}) / Tc = 1e-3 / 1e-3
  const fdcmac::test::ColumnRow lap = fdcmac::test::column_row([&](fdcmac::ColumnSink& out) { law.lap_columns(out); });
  REQUIRE(lap.names.size() == p + 1);
  CHECK(lap.names.back() == "mass_hat_total_kg");
}

TEST_CASE("adaptive_ct on a chain adapts to a payload the model does not know", "[adaptive_ct][adaptive_ct_arms][sim]") {
  const Eigen::Vector3d g(0.0, -9.81, 0.0);
  const auto model = UrdfArm::from_file(robot("three_link_planar.urdf"), g);
  fdcmac::PlantT<ArmDynamics> plant(model->with_payload(1.0));
  const double lap = 4.0;
  const std::vector<double> from{0.3, -0.8, 0.5}, to{1.2, -1.6, 1.1};
  std::vector<fdcmac::JointSignal> joints;
  for (std::size_t i = 0; i < from.size(); ++i) joints.emplace_back(fdcmac::MinJerkCycle{{from[i], to[i]}, 0.1 * lap});
  const fdcmac::JointTask task(lap, std::move(joints));
  const int laps = 4;
  // Only the masses adapt (Γ 0 for m·c and I; a larger Γ_m, 1, makes M̂ indefinite within a lap): the payload is a point mass at the tool frame's
  // origin, so only the tool segment's mass is wrong, and a chain has no projection to keep M̂
  // positive definite while the small inertias move.
  const auto measure = [&](double gamma) {
    fdcmac::ChainRegressor y(*model);
    VecX theta0 = y.parameters_of_arm();
    VecX gains = fdcmac::chain_gains(y, Eigen::Vector3d(gamma, 0.0, 0.0));
    ChainAct law(std::move(y), std::move(theta0), ChainActParams{{std::move(gains), 1e-3}, 10.0, 4.0, true});
    fdcmac::SimulationOptions o;
    o.dt = 1e-3;
    o.iterations = laps;
    o.recorder.trace_iterations = {};
    const fdcmac::SimulationResult r = fdcmac::simulate(plant, task, law, o);
    REQUIRE_FALSE(r.status.diverged);
    std::vector<double> rms;
    for (std::size_t l = 0; l < static_cast<std::size_t>(laps); ++l) rms.push_back(act_column(r.iterations, "rms_q_err_2_rad", l));
    return std::make_pair(rms, act_column(r.iterations, "mass_hat_total_kg", static_cast<std::size_t>(laps - 1)));
  };
  const auto [fixed, fixed_mass] = measure(0.0);
  const auto [adapted, adapted_mass] = measure(0.1);
  CAPTURE(fixed, adapted, fixed_mass, adapted_mass);
  // Measured: without adaptation 0.108 → 0.152 rad (Kp = Kv = k leaves a pole near −1 rad/s);
  // with Γ_m = 0.1: 0.040 → 3.9e-3 → 4.1e-4 rad, and Σ m̂ 4.5 → 5.4996 kg (truth 5.5).
  CHECK(fixed.back() > 0.1);
  CHECK(adapted[1] < 0.2 * adapted[0]);
  CHECK(adapted.back() < 0.01 * fixed.back());
  CHECK(adapted_mass == Approx(fixed_mass + 1.0).margin(0.05));  // model + the 1 kg payload
}

TEST_CASE("adaptive_ct on a chain: an estimate whose M̂ is not positive definite stops the run", "[adaptive_ct][adaptive_ct_arms]") {
  // θ̂(0) = −θ: M̂ = −M, negative definite; the first step has no update, the second cannot solve.
  const auto arm = UrdfArm::from_file(robot("three_link_planar.urdf"), Eigen::Vector3d(0.0, -9.81, 0.0));
  fdcmac::ChainRegressor y(*arm);
  VecX theta0 = -y.parameters_of_arm();
  const int p = y.parameters();
  ChainAct law(std::move(y), std::move(theta0), ChainActParams{{VecX::Constant(p, 1.0), 1e-3}, 2.0, 1.0, true});
  ControlInputT<ArmDynamics> in;
  in.q = Eigen::Vector3d(0.3, -0.8, 0.5);
  in.dq = Eigen::Vector3d(0.2, 0.1, -0.3);
  in.ref.q = in.q + Eigen::Vector3d(0.01, 0.0, 0.0);
  in.ref.dq = in.dq;
  in.ref.ddq = Eigen::Vector3d::Zero();
  law.compute(in);
  CHECK(law.fault() == std::nullopt);
  law.compute(in);
  REQUIRE(law.fault().has_value());
  CHECK(law.faulted());
  CHECK_THAT(*law.fault(), Catch::Matchers::Contains("M̂(q) is not positive definite"));
}

TEST_CASE("cli: adaptive_ct's two-link Γ on a described arm exits 2 at its place, nothing written", "[adaptive_ct][adaptive_ct_arms][cli]") {
  const fdcmac::test::TempDir dir("cli-adaptive-ct");
  const std::string config = dir.file("bad.yaml");
  fdcmac::test::write_text(config, "arm: {description: \"" + robot("three_link_planar.urdf") +
                                       "\"}\njoint_task: {from: [0, 0, 0], to: [1, 1, 1]}\n"
                                       "controller: {type: adaptive_ct, adaptation: [1, 2, 3, 4, 5]}\n");
  const std::string out = dir.file("out");
  const auto r = fdcmac::test::run_cli("run \"" + config + "\" --out \"" + out + "\"", dir);
  CHECK(r.status == 2);
  CHECK_THAT(r.output, Catch::Matchers::Contains("bad.yaml:3:45: controller.adaptation: expected no `adaptation` with arm.description"));
  CHECK_FALSE(std::filesystem::exists(out));
}
