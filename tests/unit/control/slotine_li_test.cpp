// Tests for SlotineLiT (control/slotine_li) on both model types and for SlotineLiT<ArmDynamics>, its chain
// instantiation with the numerically built regressor (model/arm_regressor_chain): at θ̂ = θ the
// torque is M q̈r + C q̇r + G − K_D s of the closed form on both; θ̂'s columns on a chain are named
// by the regressor and hold the description's inertial parameters; Y θ is the Newton–Euler
// torque; with Γ = 0 and θ̂ = θ it is the exact-model law and tracks to micrometres; on two joints
// its torque is the two-link law's; with adaptation and a payload the model does not know, the
// tracking error falls lap by lap; V = ½ sᵀ M s + ½ θ̃ᵀ Γ⁻¹ θ̃ does not grow.
#include "fdcmac/control/slotine_li.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <tuple>

#include <catch2/catch.hpp>

#include "controller_columns.hpp"
#include "robot_files.hpp"
#include "two_link_models.hpp"

#include "fdcmac/model/arm_regressor.hpp"
#include "fdcmac/model/arm_regressor_chain.hpp"
#include "fdcmac/model/plant.hpp"
#include "fdcmac/model/two_link_dynamics.hpp"
#include "fdcmac/sim/simulator.hpp"
#include "fdcmac/task/joint_task.hpp"

using fdcmac::ArmDynamics;
using fdcmac::ControlInputT;
using fdcmac::ControllerT;
using fdcmac::JointTask;
using fdcmac::PlantT;
using fdcmac::SimulationOptions;
using fdcmac::SimulationResult;
using fdcmac::SlotineLiT;
using fdcmac::SlotineLiParamsT;
using fdcmac::UrdfArm;
using fdcmac::VecX;
using fdcmac::test::robot;

namespace {

const Eigen::Vector3d kSlotineGravity(0.0, -9.81, 0.0);  // the planar arm in its vertical plane

double slotine_column(const fdcmac::Table& t, const std::string& name, std::size_t row) {
  const auto it = std::find(t.columns.begin(), t.columns.end(), name);
  REQUIRE(it != t.columns.end());
  return t.at(row, static_cast<std::size_t>(it - t.columns.begin()));
}

// Every joint swings between two angles and back in one lap (min-jerk, a dwell at each end).
JointTask slotine_swing(double lap_time) {
  const std::vector<double> from{0.3, -0.8, 0.5}, to{1.2, -1.6, 1.1};
  std::vector<fdcmac::JointSignal> joints;
  for (std::size_t i = 0; i < from.size(); ++i) joints.emplace_back(fdcmac::MinJerkCycle{{from[i], to[i]}, 0.1 * lap_time});
  return JointTask(lap_time, std::move(joints));
}

SimulationOptions slotine_options(int laps) {
  SimulationOptions o;
  o.dt = 1e-3;
  o.iterations = laps;
  o.recorder.trace_iterations = {};
  return o;
}

// SlotineLiT<ArmDynamics> with the arm's own regressor; θ̂(0) = θ of `model`.
SlotineLiT<ArmDynamics> slotine_on(const UrdfArm& model, double lambda, double kd, double gamma) {
  fdcmac::ChainRegressor y = model.regressor();
  VecX theta0 = y.parameters_of_arm();
  const int p = y.parameters();
  return SlotineLiT<ArmDynamics>(std::move(y), std::move(theta0),
                    SlotineLiParamsT<ArmDynamics>{{VecX::Constant(p, gamma), 1e-3}, lambda, VecX::Constant(model.joints(), kd)});
}

// Records V = ½ sᵀ M(q) s + ½ θ̃ᵀ Γ⁻¹ θ̃ at every control step, before the law's own step.
class LyapunovProbe final : public ControllerT<ArmDynamics> {
 public:
  LyapunovProbe(SlotineLiT<ArmDynamics>& law, const UrdfArm& plant, double lambda, double gamma)
      : law_(law), plant_(plant), theta_(plant.regressor().parameters_of_arm()), lambda_(lambda), gamma_(gamma) {}
  VecX compute(const ControlInputT<ArmDynamics>& in) override {
    const VecX s = (in.dq - in.ref.dq) + lambda_ * (in.q - in.ref.q);
    const VecX err = law_.estimate() - theta_;
    values.push_back(0.5 * s.dot(plant_.mass_matrix(in.q) * s) + 0.5 * err.squaredNorm() / gamma_);
    s_squared.push_back(s.squaredNorm());
    return law_.compute(in);
  }
  std::vector<double> values, s_squared;  // V and sᵀs at each control step

 private:
  SlotineLiT<ArmDynamics>& law_;
  const UrdfArm& plant_;
  VecX theta_;
  double lambda_, gamma_;
};

}  // namespace

TEST_CASE("slotine_li with the exact parameters and no adaptation tracks the three-link arm to micrometres", "[slotine_li][sim]") {
  const auto arm = UrdfArm::from_file(robot("three_link_planar.urdf"), kSlotineGravity);
  PlantT<ArmDynamics> plant(arm->with_payload(0.5));
  const auto& real = dynamic_cast<const UrdfArm&>(plant.arm());
  SlotineLiT<ArmDynamics> law = slotine_on(real, 20.0, 20.0, 0.0);
  const SimulationResult r = simulate(plant, slotine_swing(4.0), law, slotine_options(2));
  REQUIRE_FALSE(r.status.diverged);
  for (int j = 1; j <= 3; ++j) {
    const double rms = slotine_column(r.iterations, fmt::format("rms_q_err_{}_rad", j), 1);
    CAPTURE(j, rms);
    CHECK(rms < 2e-5);
  }
  CHECK(slotine_column(r.iterations, "max_pos_err_m", 1) < 5e-5);  // measured 34 µm at 1 ms (the zero-order hold)
  CHECK(law.estimate() == real.regressor().parameters_of_arm());  // Γ = 0 froze θ̂
}

TEST_CASE("slotine_li on a two-joint chain gives the two-link law's torque", "[slotine_li]") {
  // two_link.urdf is the thesis arm; the two-link law with θ̂(0) = θ of the same arm.
  const auto arm = UrdfArm::from_file(robot("two_link.urdf"), kSlotineGravity);
  SlotineLiT<ArmDynamics> n_law = slotine_on(*arm, 5.0, 20.0, 0.0);
  fdcmac::SlotineLiParams p;
  p.lambda = 5.0;
  p.kd = fdcmac::Vec2(20.0, 20.0);
  fdcmac::SlotineLi two_law(fdcmac::Arm(fdcmac::ArmParams{0.6, 0.6, 1.0, 1.0, 9.81}), p);
  ControlInputT<ArmDynamics> in;
  in.q = fdcmac::Vec2(0.4, -1.0);
  in.dq = fdcmac::Vec2(0.3, 0.2);
  in.ref.q = fdcmac::Vec2(0.5, -1.1);
  in.ref.dq = fdcmac::Vec2(0.1, 0.0);
  in.ref.ddq = fdcmac::Vec2(-0.7, 0.4);
  fdcmac::ControlInput in2;
  in2.q = in.q;
  in2.dq = in.dq;
  in2.ref.q = in.ref.q;
  in2.ref.dq = in.ref.dq;
  in2.ref.ddq = in.ref.ddq;
  const VecX tau = n_law.compute(in);
  const fdcmac::Vec2 expected = two_law.compute(in2);
  CHECK(tau(0) == Approx(expected(0)).epsilon(1e-12));
  CHECK(tau(1) == Approx(expected(1)).epsilon(1e-12));
  CHECK(n_law.sliding_variable()(0) == Approx(two_law.sliding_variable()(0)).epsilon(1e-15));
}

TEST_CASE("slotine_li on a chain adapts to a payload the model does not know: the error falls lap by lap", "[slotine_li][sim][slow]") {
  const auto model = UrdfArm::from_file(robot("three_link_planar.urdf"), kSlotineGravity);
  PlantT<ArmDynamics> plant(model->with_payload(1.0));
  const auto measure = [&](double gamma) {
    SlotineLiT<ArmDynamics> law = slotine_on(*model, 5.0, 20.0, gamma);
    const SimulationResult r = simulate(plant, slotine_swing(4.0), law, slotine_options(8));
    REQUIRE_FALSE(r.status.diverged);
    std::vector<double> rms;
    for (std::size_t lap = 0; lap < 8; ++lap) rms.push_back(slotine_column(r.iterations, "rms_q_err_2_rad", lap));
    return std::make_pair(rms, slotine_column(r.iterations, "mass_hat_total_kg", 7));
  };
  const auto [fixed, fixed_mass] = measure(0.0);
  const auto [adapted, adapted_mass] = measure(10.0);
  CAPTURE(fixed, adapted, fixed_mass, adapted_mass);
  // Without adaptation the error repeats every lap; with it, it falls and ends far below.
  CHECK(fixed.back() == Approx(fixed[1]).epsilon(0.01));
  for (std::size_t lap = 2; lap < adapted.size(); ++lap) CHECK(adapted[lap] < adapted[lap - 1]);
  CHECK(adapted.back() < 0.2 * fixed.back());
  // The estimated total mass moved toward the truth (model + 1 kg).
  CHECK(adapted_mass > fixed_mass + 0.3);
}

TEST_CASE("slotine_li on a chain: V = ½ sᵀ M s + ½ θ̃ᵀ Γ⁻¹ θ̃ does not grow along a run", "[slotine_li][sim]") {
  const auto model = UrdfArm::from_file(robot("three_link_planar.urdf"), kSlotineGravity);
  PlantT<ArmDynamics> plant(model->with_payload(1.0));
  const auto& real = dynamic_cast<const UrdfArm&>(plant.arm());
  const double lambda = 5.0, gamma = 10.0, kd = 20.0;
  // The worst one-step rise of V and the drift of V(t) + ∫ sᵀ K_D s dt from V(0), at step dt.
  const auto run = [&](double dt) {
    fdcmac::ChainRegressor y = model->regressor();
    VecX theta0 = y.parameters_of_arm();
    const int p = y.parameters();
    SlotineLiT<ArmDynamics> law(std::move(y), std::move(theta0),
                   SlotineLiParamsT<ArmDynamics>{{VecX::Constant(p, gamma), dt}, lambda, VecX::Constant(3, kd)});
    LyapunovProbe probe(law, real, lambda, gamma);
    SimulationOptions o = slotine_options(1);
    o.dt = dt;
    const SimulationResult r = simulate(plant, slotine_swing(4.0), probe, o);
    REQUIRE_FALSE(r.status.diverged);
    const std::vector<double>& v = probe.values;
    double worst_rise = 0.0, dissipated = 0.0, worst_drift = 0.0;
    for (std::size_t k = 1; k < v.size(); ++k) {
      worst_rise = std::max(worst_rise, (v[k] - v[k - 1]) / v[0]);
      dissipated += dt * kd * probe.s_squared[k - 1];
      worst_drift = std::max(worst_drift, std::abs(v[k] + dissipated - v[0]) / v[0]);
    }
    return std::make_tuple(worst_rise, worst_drift, v.back() / v.front());
  };
  const auto [rise, drift, end] = run(1e-3);
  const auto [rise_fine, drift_fine, end_fine] = run(0.5e-3);
  CAPTURE(rise, drift, end, rise_fine, drift_fine, end_fine);
  // Continuous time: V̇ = −sᵀ K_D s ≤ 0. Sampled with Euler on θ̂ and a zero-order hold on τ, a
  // step may rise by the integration error only: small, and smaller at a smaller step.
  // Measured: rise 7.4e-4 → 1.8e-4 (O(dt²) per step), drift 3.4 % → 1.6 % (O(dt) over the run).
  CHECK(rise < 1e-3);
  CHECK(rise_fine < 0.3 * rise);
  CHECK(drift < 0.05);
  CHECK(drift_fine < 0.6 * drift);
  CHECK(end < 0.9);
}

namespace {

// The law's gains on either model type: λ = 5, K_D = diag(20, 10), Γ = 0 (θ̂ stays θ).
fdcmac::SlotineLiParams frozen_slotine_params(const fdcmac::Arm& /*model*/) {
  fdcmac::SlotineLiParams p;
  p.kd = fdcmac::Vec2(20.0, 10.0);
  return p;
}
SlotineLiParamsT<ArmDynamics> frozen_slotine_params(const fdcmac::ArmDynamics& model) {
  return SlotineLiParamsT<ArmDynamics>{{VecX::Zero(fdcmac::ChainRegressor(model).parameters()), 1e-3}, 5.0, fdcmac::Vec2(20.0, 10.0)};
}

}  // namespace

TEMPLATE_TEST_CASE("slotine_li: at θ̂ = θ the torque is M q̈r + F q̇r + G − K_D s of the closed form", "[slotine_li]",
                   fdcmac::Arm, fdcmac::ArmDynamics) {
  // The vertical thesis arm, as the closed form and as two_link.urdf; the expected torque from
  // the closed form's M, F (eq. 4.1.0.2–3, Christoffel-consistent: Ṁ − 2F skew) and G, not from
  // any regressor.
  using Model = fdcmac::test::TwoLinkModel<TestType>;
  const auto model = Model::make(9.81);
  const TestType& m = Model::ref(model);
  fdcmac::SlotineLiT<TestType> law(m, frozen_slotine_params(m));
  const fdcmac::Vec2 q(0.4, -1.0), dq(0.3, 0.2), qd(0.5, -1.1), dqd(0.1, 0.0), ddqd(-0.7, 0.4);
  const auto tau = law.compute(fdcmac::test::two_link_input<TestType>(q, dq, qd, dqd, ddqd));
  const double lambda = 5.0;
  const fdcmac::Vec2 e1 = q - qd, e2 = dq - dqd;
  const fdcmac::Vec2 s = e2 + lambda * e1, dq_r = dqd - lambda * e1, ddq_r = ddqd - lambda * e2;
  const fdcmac::Arm arm(fdcmac::ArmParams{0.6, 0.6, 1.0, 1.0, 9.81});
  const fdcmac::Vec2 expected =
      arm.mass_matrix(q) * ddq_r + arm.coriolis_matrix(q, dq) * dq_r + arm.gravity_vector(q) - fdcmac::Vec2(20.0, 10.0).cwiseProduct(s);
  CHECK(tau(0) == Approx(expected(0)).epsilon(1e-12));
  CHECK(tau(1) == Approx(expected(1)).epsilon(1e-12));
  CHECK(law.sliding_variable()(0) == Approx(s(0)).epsilon(1e-15));
  CHECK(law.sliding_variable()(1) == Approx(s(1)).epsilon(1e-15));
  CHECK(law.fault() == std::nullopt);
}

TEST_CASE("slotine_li on a chain: θ̂'s columns are named by the regressor and hold the description's inertial parameters", "[slotine_li]") {
  const auto arm = UrdfArm::from_file(robot("three_link_planar.urdf"), kSlotineGravity);
  SlotineLiT<ArmDynamics> law = slotine_on(*arm, 5.0, 20.0, 0.0);
  ControlInputT<ArmDynamics> in;
  in.q = Eigen::Vector3d(0.3, -0.8, 0.5);
  in.dq = Eigen::Vector3d(0.2, 0.1, -0.3);
  in.ref.q = Eigen::Vector3d(0.35, -0.85, 0.4);
  in.ref.dq = Eigen::Vector3d::Zero();
  in.ref.ddq = Eigen::Vector3d(0.5, -0.2, 0.1);
  law.compute(in);
  const fdcmac::test::ColumnRow trace = fdcmac::test::column_row([&](fdcmac::ColumnSink& out) { law.trace_columns(out); });
  const std::vector<UrdfArm::Segment> segments = arm->segments();
  REQUIRE(trace.names.size() == 10 * segments.size() + 3);  // θ̂, s_1 … s_3; no projection column
  double mass = 0.0;
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const UrdfArm::Segment& seg = segments[k];
    CAPTURE(seg.link);
    // θ_s = [m, m·c, I about the frame's origin]: I_O = I_c + m (|c|² 1 − c cᵀ) (parallel axes).
    const Eigen::Matrix3d i_o = seg.inertia + seg.mass * (seg.com.squaredNorm() * Eigen::Matrix3d::Identity() - seg.com * seg.com.transpose());
    const double expected[10] = {seg.mass,      seg.mass * seg.com(0), seg.mass * seg.com(1), seg.mass * seg.com(2), i_o(0, 0),
                                 i_o(0, 1),     i_o(0, 2),             i_o(1, 1),             i_o(1, 2),             i_o(2, 2)};
    const char* names[10] = {"m_hat_kg", "mcx_hat_kg_m", "mcy_hat_kg_m", "mcz_hat_kg_m", "ixx_hat_kg_m2",
                             "ixy_hat_kg_m2", "ixz_hat_kg_m2", "iyy_hat_kg_m2", "iyz_hat_kg_m2", "izz_hat_kg_m2"};
    for (std::size_t j = 0; j < 10; ++j) {
      CHECK(trace.names[10 * k + j] == seg.link + "_" + names[j]);
      CHECK(trace.values[10 * k + j] == Approx(expected[j]).margin(1e-14));
    }
    mass += seg.mass;
  }
  CHECK(trace.names[10 * segments.size()] == "s_1_rad_s");
  const fdcmac::test::ColumnRow lap = fdcmac::test::column_row([&](fdcmac::ColumnSink& out) { law.lap_columns(out); });
  REQUIRE(lap.names.size() == 10 * segments.size() + 1);  // θ̂ and Σ m̂; no projection count
  CHECK(lap.names.back() == "mass_hat_total_kg");
  CHECK(lap.values.back() == Approx(mass).epsilon(1e-14));
}

TEST_CASE("ChainRegressor: Y(q, q̇, q̇, q̈) θ is the Newton–Euler torque M q̈ + V + G", "[slotine_li]") {
  for (const auto& [file, g] : {std::pair<const char*, Eigen::Vector3d>{"three_link_planar.urdf", kSlotineGravity},
                                {"ur5.urdf", Eigen::Vector3d(0.0, 0.0, -9.81)}}) {
    CAPTURE(file);
    const auto arm = UrdfArm::from_file(robot(file), g);
    const fdcmac::ChainRegressor y(*arm);
    const int n = arm->joints();
    const VecX q = VecX::LinSpaced(n, 0.3, -0.9), dq = VecX::LinSpaced(n, -0.4, 0.6), a = VecX::LinSpaced(n, 1.0, -0.5);
    const VecX tau = y(q, dq, dq, a) * y.parameters_of_arm();
    const VecX expected = arm->inverse_dynamics(q, dq, a);
    CHECK((tau - expected).cwiseAbs().maxCoeff() < 1e-10 * (1.0 + expected.cwiseAbs().maxCoeff()));
  }
  CHECK_THROWS_WITH(fdcmac::ChainRegressor(fdcmac::TwoLinkDynamics(fdcmac::ArmParams{})),
                    Catch::Matchers::Contains("needs a model from a robot description"));
}
