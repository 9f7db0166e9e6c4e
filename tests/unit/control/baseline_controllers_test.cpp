// Tests for the baseline controllers of issue 7: pd (pd_controller.hpp), slotine_li
// (slotine_li.hpp), adaptive_ct (adaptive_computed_torque.hpp), their parameter projection
// (parameter_projection.hpp) and their construction from a config (the controller registry).
#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/LU>
#include <catch2/catch.hpp>

#include "controller_columns.hpp"

#include "fdcmac/control/adaptive_computed_torque.hpp"
#include "fdcmac/control/computed_torque.hpp"
#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/control/parameter_projection.hpp"
#include "fdcmac/control/pd_controller.hpp"
#include "fdcmac/model/rk4.hpp"
#include "fdcmac/sim/simulator.hpp"
#include "fdcmac/control/slotine_li.hpp"
#include "fdcmac/control/adaptive_ct_config.hpp"
#include "fdcmac/control/parameter_estimate_config.hpp"
#include "reference_data.hpp"
#include "two_link_models.hpp"

using namespace fdcmac;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {


// A persistently exciting joint reference: two sinusoids per joint with incommensurate
// frequencies around a reachable posture (q2 stays in [−2.4, −0.6], away from q2 = 0).
JointReference exciting_reference(double t) {
  const double w[4] = {1.1, 2.3, 1.7, 3.1};  // rad/s
  const double A[4] = {0.5, 0.3, 0.4, 0.35}; // rad
  JointReference r;
  r.q = Vec2(0.8 + A[0] * std::sin(w[0] * t) + A[1] * std::sin(w[1] * t),
             -1.5 + A[2] * std::sin(w[2] * t) + A[3] * std::cos(w[3] * t));
  r.dq = Vec2(A[0] * w[0] * std::cos(w[0] * t) + A[1] * w[1] * std::cos(w[1] * t),
              A[2] * w[2] * std::cos(w[2] * t) - A[3] * w[3] * std::sin(w[3] * t));
  r.ddq = Vec2(-A[0] * w[0] * w[0] * std::sin(w[0] * t) - A[1] * w[1] * w[1] * std::sin(w[1] * t),
               -A[2] * w[2] * w[2] * std::sin(w[2] * t) - A[3] * w[3] * w[3] * std::cos(w[3] * t));
  return r;
}

// Closed loop on `plant`: RK4 at dt, controller every dt (Tc = dt), torque held over the step,
// starting at the reference's initial state. Calls observe(input, tau) after every
// control step (before the plant step).
template <class Reference, class Observe>
void run_closed_loop(const Arm& plant, Controller& c, Reference&& reference, double dt, double duration,
                     Observe&& observe) {
  const JointReference r0 = reference(0.0);
  Vec4 x;
  x << r0.q, r0.dq;
  const long steps = std::lround(duration / dt);
  for (long k = 0; k < steps; ++k) {
    ControlInput in;
    in.t = k * dt;
    in.q = x.head<2>();
    in.dq = x.tail<2>();
    in.ref = reference(in.t);
    const Vec2 tau = c.compute(in);
    observe(in, tau);
    x = rk4_step(x, dt, [&](const Vec4& s) { return plant.state_derivative(s, tau); });
  }
}

ArmParams scaled(const ArmParams& p, double factor) {
  ArmParams s = p;
  s.m1 *= factor;
  s.m2 *= factor;
  return s;
}

}  // namespace


TEMPLATE_TEST_CASE("pd: the torque law by hand", "[baseline][pd]", Arm, ArmDynamics) {
  // reference_values.json dynamics[2]: q = (1, -1), m1 = m2 = 0.6. On both model types: the closed
  // form, and two_link.urdf through ArmDynamics (its M, G by Newton–Euler).
  using Model = test::TwoLinkModel<TestType>;
  const Json entry = test::reference_values()["dynamics"][2];
  const Vec2 q = test::to_vec2(entry["q"]);
  const Vec2 dq = test::to_vec2(entry["qdot"]);
  // e1 = (0.01, -0.02), e2 = (0.03, 0.04)
  const ControlInputT<TestType> in =
      test::two_link_input<TestType>(q, dq, q - Vec2(0.01, -0.02), dq - Vec2(0.03, 0.04), Vec2(0.2, -0.1));
  const Mat2 M = test::to_mat2(entry["M"]);
  const PdParamsT<TestType> gains{Model::vec(Vec2(100.0, 50.0)), Model::vec(Vec2(20.0, 10.0)), false};
  PdT<TestType> pd(Model::make(), gains);
  const ArmVec<TestType> tau = pd.compute(in);
  CHECK_THAT(tau(0), WithinRel(-100.0 * 0.01 - 20.0 * 0.03, 1e-12));
  CHECK_THAT(tau(1), WithinRel(-50.0 * -0.02 - 10.0 * 0.04, 1e-12));
  PdParamsT<TestType> with_ff = gains;
  with_ff.feedforward = true;
  PdT<TestType> ff(Model::make(), with_ff);
  const Vec2 expected_ff = Vec2(-1.6, 0.6) + M * Vec2(0.2, -0.1);
  CHECK_THAT(ff.compute(in)(0), WithinRel(expected_ff(0), 1e-12));
  CHECK_THAT(ff.compute(in)(1), WithinRel(expected_ff(1), 1e-12));
  // Gravity compensation: G(q) = [p4 c1 + p5 c12, p5 c12], p4 = 1.2·9.81, p5 = 0.6·9.81 (q1 + q2 = 0).
  PdT<TestType> vertical(Model::make(9.81), gains);
  const Vec2 g(1.2 * 9.81 * std::cos(1.0) + 0.6 * 9.81, 0.6 * 9.81);
  CHECK_THAT(vertical.compute(in)(0), WithinRel(-1.6 + g(0), 1e-12));
  CHECK_THAT(vertical.compute(in)(1), WithinRel(0.6 + g(1), 1e-12));
  CHECK_THROWS_AS(PdT<TestType>(Model::make(), PdParamsT<TestType>{Model::vec(Vec2(0.0, 1.0)), Model::vec(Vec2(1.0, 1.0)), true}),
                  std::invalid_argument);
}

TEST_CASE("slotine_li: V = sMs/2 + err Gamma^-1 err/2 does not rise along the closed loop", "[baseline][slotine_li]") {
  // Continuous time: V̇ = −sᵀK_D s ≤ 0 (slotine_li.hpp). At Tc = dt = 0.1 ms the zero-order hold
  // and the Euler step of θ̂ add O(Tc²) per step; the largest one-step rise measured is
  // 1.7e-6·V(0), so the bound 1e-5·V(0) leaves room and still fails for any sign error in the law
  // (which makes V grow by orders of magnitude).
  const Arm plant(ArmParams{});
  const ArmParameters theta = arm_parameters(plant);
  SlotineLiParams p;
  p.adaptation = {20, 20, 20, 0, 0};
  p.control_period = 1e-4;
  SlotineLi c(Arm(scaled(plant.params(), 0.7)), p);
  const ArmParameters gamma_inv = Eigen::Vector3d::Constant(1.0 / 20.0);
  ArmParameters estimate = c.estimate();  // θ̂ used by the current step (before its update)
  double V_prev = -1.0, V0 = -1.0, max_rise = -1e300;
  run_closed_loop(plant, c, exciting_reference, 1e-4, 20.0, [&](const ControlInput& in, const Vec2&) {
    const Vec2 s = c.sliding_variable();
    const ArmParameters err = estimate - theta;
    const double V = 0.5 * s.dot(plant.mass_matrix(in.q) * s) + 0.5 * err.dot(gamma_inv.cwiseProduct(err));
    if (V0 < 0.0) V0 = V;
    if (V_prev >= 0.0) max_rise = std::max(max_rise, V - V_prev);
    V_prev = V;
    estimate = c.estimate();
  });
  REQUIRE(V0 > 0.0);
  CHECK(max_rise < 1e-5 * V0);
  CHECK(V_prev < 1e-3 * V0);
}

TEST_CASE("slotine_li: one step of the law and of the update by hand", "[baseline][slotine_li]") {
  const Arm model(ArmParams{0.5, 0.9, 1.0, 1.0});
  ControlInput in;
  in.q = Vec2(1.0, -1.2);
  in.dq = Vec2(0.3, -0.2);
  in.ref.q = in.q - Vec2(0.02, -0.01);
  in.ref.dq = in.dq - Vec2(-0.05, 0.04);
  in.ref.ddq = Vec2(0.4, -0.3);
  const double lambda = 3.0, Tc = 2e-3;
  SlotineLi c(model, SlotineLiParams{{{10, 20, 30, 0, 0}, 0.2, Tc}, lambda, Vec2(7.0, 5.0)});
  const Vec2 e1(0.02, -0.01), e2(-0.05, 0.04);
  const Vec2 s = e2 + lambda * e1;
  const Vec2 dq_r = in.ref.dq - lambda * e1, ddq_r = in.ref.ddq - lambda * e2;
  // Y θ̂ = M̂ q̈r + F̂(q, q̇) q̇r with θ̂ = θ of the model.
  const Vec2 expected = model.mass_matrix(in.q) * ddq_r + model.coriolis_matrix(in.q, in.dq) * dq_r - Vec2(7.0 * s(0), 5.0 * s(1));
  const Vec2 tau = c.compute(in);
  CHECK_THAT(tau(0), WithinRel(expected(0), 1e-12));
  CHECK_THAT(tau(1), WithinRel(expected(1), 1e-12));
  const ArmRegressor Y = arm_regressor(in.q, in.dq, dq_r, ddq_r, false);
  const Eigen::Vector3d step = Tc * Eigen::Vector3d(10, 20, 30).cwiseProduct(Y.transpose() * s);
  CHECK_THAT(c.estimate()(0), WithinRel(model.p1() - step(0), 1e-12));
  CHECK_THAT(c.estimate()(1), WithinRel(model.p2() - step(1), 1e-12));
  CHECK_THAT(c.estimate()(2), WithinRel(model.p3() - step(2), 1e-12));
}

TEST_CASE("slotine_li: with a persistently exciting reference the estimates converge", "[baseline][slotine_li]") {
  // θ̂(0) = 0.7 θ (both masses 30 % low). Reference: two sinusoids per joint. Measured at
  // Tc = dt = 1 ms: the relative errors fall below 0.5 % within 5 s (no gravity) and 1.6 %
  // within 10 s (gravity, whose parameters adapt with Γ = 100); they then wander by ≤ 0.6 %, the
  // zero-order hold's bias. Bounds: 2 % at every control step after 10 s (no gravity) / 15 s
  // (gravity), and max |e1| over the last 5 s below 2e-4 rad.
  for (const bool gravity : {false, true}) {
    CAPTURE(gravity);
    const Arm plant(ArmParams{0.6, 0.6, 1.0, 1.0, gravity ? 9.81 : 0.0});
    const ArmParameters theta = arm_parameters(plant);
    SlotineLiParams p;
    p.adaptation = {20, 20, 20, 100, 100};
    SlotineLi c(Arm(scaled(plant.params(), 0.7)), p);
    REQUIRE(c.estimate().size() == theta.size());
    CHECK_THAT(c.estimate()(0), WithinRel(0.7 * theta(0), 1e-12));
    const double settle = gravity ? 15.0 : 10.0, duration = 30.0;
    double worst_rel = 0.0, worst_e1 = 0.0;
    run_closed_loop(plant, c, exciting_reference, 1e-3, duration, [&](const ControlInput& in, const Vec2&) {
      if (in.t >= settle) worst_rel = std::max(worst_rel, (c.estimate() - theta).cwiseQuotient(theta).cwiseAbs().maxCoeff());
      if (in.t >= duration - 5.0) worst_e1 = std::max(worst_e1, (in.q - in.ref.q).cwiseAbs().maxCoeff());
    });
    CHECK(worst_rel < 0.02);
    CHECK(worst_e1 < 2e-4);
    CHECK_FALSE(c.fault());
  }
}

namespace {

SimulationResult run_square(Controller& c, const Arm& plant, int laps) {
  const SquareTask task(SquareTaskParams{}, plant.params());
  SimulationOptions o;
  o.iterations = laps;
  o.recorder.trace_iterations = {};
  return simulate(plant, task, c, o);
}

std::vector<double> column(const Table& t, const std::string& name) {
  const std::size_t c = t.column(name);
  REQUIRE(c < t.columns.size());
  std::vector<double> out;
  for (std::size_t r = 0; r < t.rows(); ++r) out.push_back(t.at(r, c));
  return out;
}

}  // namespace

TEST_CASE("slotine_li: on the square with a 1 kg payload the tracking error falls lap by lap", "[baseline][slotine_li][sim]") {
  // Plant m2 = 1.6 kg, θ̂(0) from the nominal m2 = 0.6 kg (p2, p3 off by a factor 2.7), default
  // gains. Each lap's RMS position error must be below the previous lap's, and the 10th lap's
  // max error below 1/5 of the first's and below 2e-4 m (measured: 1.09e-3 m → 9.1e-5 m; the
  // decrease is geometric, about 0.8 per lap after lap 2).
  const Arm plant(ArmParams{0.6, 1.6, 1.0, 1.0});
  SlotineLiParams p;
  p.adaptation = kDefaultAdaptation;
  SlotineLi c(Arm(ArmParams{}), p);
  const SimulationResult r = run_square(c, plant, 10);
  REQUIRE_FALSE(r.status.diverged);
  const std::vector<double> rms = column(r.iterations, "rms_pos_err_m"), max = column(r.iterations, "max_pos_err_m");
  REQUIRE(rms.size() == 10);
  for (std::size_t k = 1; k < rms.size(); ++k) {
    CAPTURE(k);
    CHECK(rms[k] < rms[k - 1]);
  }
  CHECK(max.back() < max.front() / 5.0);
  CHECK(max.back() < 2e-4);
  // The lap columns carry θ̂ at the end of each lap.
  CHECK(column(r.iterations, "p3_hat_kg_m2").back() == c.estimate()(2));
}

TEST_CASE("adaptive_ct: from the exact parameters it is the computed torque law", "[baseline][adaptive_ct]") {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const double g : {0.0, 9.81}) {
    const Arm model(ArmParams{0.7, 1.3, 1.0, 0.9, g});
    for (const bool ff : {true, false}) {
      ComputedTorque ct(model, ComputedTorqueParams{2.0, ff});
      // Γ = 0: θ̂ stays θ, so every step must agree, not only the first.
      AdaptiveComputedTorque act(model, AdaptiveComputedTorqueParams{{{0, 0, 0, 0, 0}, 0.2, 1e-3}, 2.0, 1.0, ff});
      for (int n = 0; n < 50; ++n) {
        ControlInput in;
        in.t = n * 1e-3;
        in.q = Vec2(1.0 + u(rng), -1.5 + u(rng));
        in.dq = Vec2(u(rng), u(rng));
        in.ref.q = in.q + 0.1 * Vec2(u(rng), u(rng));
        in.ref.dq = in.dq + 0.1 * Vec2(u(rng), u(rng));
        in.ref.ddq = Vec2(u(rng), u(rng));
        CAPTURE(g, ff, n);
        test::check_close(act.compute(in), ct.compute(in), 1e-12, 1e-13);
        // With adaptation on, the first step (no q̈ estimate yet) gives the same torque too.
        AdaptiveComputedTorque fresh(model, AdaptiveComputedTorqueParams{{{1e3, 1e3, 1e3, 10, 10}, 0.2, 1e-3}, 2.0, 1.0, ff});
        test::check_close(fresh.compute(in), ct.compute(in), 1e-12, 1e-13);
      }
    }
  }
}

TEST_CASE("adaptive_ct: the update by hand on the second step", "[baseline][adaptive_ct]") {
  const Arm model(ArmParams{0.5, 0.9, 1.0, 1.0});
  const double k = 2.0, psi = 0.5, Tc = 1e-3;
  AdaptiveComputedTorque c(model, AdaptiveComputedTorqueParams{{{10, 20, 30, 0, 0}, 0.2, Tc}, k, psi, true});
  ControlInput a;
  a.q = Vec2(1.0, -1.2);
  a.dq = Vec2(0.3, -0.2);
  a.ref.q = a.q;
  a.ref.dq = a.dq;
  c.compute(a);
  CHECK(c.estimate() == arm_parameters(model));  // no q̈ estimate on the first step
  ControlInput b = a;
  b.dq = Vec2(0.301, -0.2015);  // q̈ ≈ (1, −1.5) rad/s²
  b.ref.q = b.q - Vec2(0.02, -0.01);
  b.ref.dq = b.dq - Vec2(-0.05, 0.04);
  c.compute(b);
  const Vec2 E1 = Vec2(-0.05, 0.04) + psi * Vec2(0.02, -0.01);
  const Vec2 ddq = (b.dq - a.dq) / Tc;
  const ArmRegressor W = arm_regressor(b.q, b.dq, b.dq, ddq, false);
  const Eigen::Vector3d step = Tc * Eigen::Vector3d(10, 20, 30).cwiseProduct(W.transpose() * (model.inverse_mass_matrix(b.q) * E1));
  CHECK_THAT(c.estimate()(0), WithinRel(model.p1() - step(0), 1e-10));
  CHECK_THAT(c.estimate()(1), WithinRel(model.p2() - step(1), 1e-10));
  CHECK_THAT(c.estimate()(2), WithinRel(model.p3() - step(2), 1e-10));
  CHECK_THROWS_AS(AdaptiveComputedTorque(model, AdaptiveComputedTorqueParams{{{}, 0.2, Tc}, k, k, true}), std::invalid_argument);
}

TEST_CASE("adaptive_ct: on the square with a 1 kg payload the tracking error falls", "[baseline][adaptive_ct][sim]") {
  // As the slotine_li case, at the thesis gain 0.5 (Kp = Kv = 0.5). The nominal computed torque
  // law itself has a lap-1 error of several cm here; adaptation must bring lap 10 below 1/100 of
  // lap 1 (measured 3.2e-2 m → 3.1e-6 m) and the estimates within 5 % of θ.
  const Arm plant(ArmParams{0.6, 1.6, 1.0, 1.0});
  AdaptiveComputedTorqueParams p;
  p.adaptation = kDefaultAdaptation;
  AdaptiveComputedTorque c(Arm(ArmParams{}), p);
  const SimulationResult r = run_square(c, plant, 10);
  REQUIRE_FALSE(r.status.diverged);
  const std::vector<double> max = column(r.iterations, "max_pos_err_m");
  CHECK(max.back() < max.front() / 100.0);
  const ArmParameters theta = arm_parameters(plant);
  CHECK((c.estimate() - theta).cwiseQuotient(theta).cwiseAbs().maxCoeff() < 0.05);
}

TEST_CASE("slotine_li and adaptive_ct: one lap on the square with a 1 kg payload", "[baseline][sim]") {
  // The set-up of the two 10-lap cases above, one lap each (their steps under the sanitizers):
  // the estimate has adapted (no claim on its direction after one lap: slotine_li's p3 overshoots),
  // stays finite, and the lap columns carry θ̂ at the end of the lap.
  const Arm plant(ArmParams{0.6, 1.6, 1.0, 1.0});
  const ArmParameters theta0 = arm_parameters(Arm(ArmParams{}));
  SlotineLiParams sp;
  sp.adaptation = kDefaultAdaptation;
  SlotineLi sl(Arm(ArmParams{}), sp);
  AdaptiveComputedTorqueParams ap;
  ap.adaptation = kDefaultAdaptation;
  AdaptiveComputedTorque act(Arm(ArmParams{}), ap);
  for (Controller* c : {static_cast<Controller*>(&sl), static_cast<Controller*>(&act)}) {
    const SimulationResult r = run_square(*c, plant, 1);
    REQUIRE_FALSE(r.status.diverged);
    REQUIRE(r.iterations.rows() == 1);
    const ArmParameters estimate = c == &sl ? sl.estimate() : act.estimate();
    CAPTURE(c == &sl);
    CHECK(estimate.allFinite());
    CHECK((estimate - theta0).cwiseAbs().maxCoeff() > 0.0);
    CHECK(column(r.iterations, "p2_hat_kg_m2").back() == estimate(1));
    CHECK(column(r.iterations, "p3_hat_kg_m2").back() == estimate(2));
  }
}

TEST_CASE("slotine_li and adaptive_ct: default gains on a vertical arm with a 1 kg payload", "[baseline][sim]") {
  // g = 9.81 m/s², plant m2 = 1.6 kg, θ̂(0) from m2 = 0.6 kg: p4, p5 start 8 N·m and 10 N·m low.
  // Measured over 10 laps: slotine_li 6.2e-2 m → 8.2e-5 m, adaptive_ct 0.58 m → 4.0e-4 m (the
  // projection acts in lap 1). Bounds: lap 10 below 1/50 of lap 1, and p4, p5 within 1 %.
  const Arm plant(ArmParams{0.6, 1.6, 1.0, 1.0, 9.81});
  const Arm model(ArmParams{0.6, 0.6, 1.0, 1.0, 9.81});
  const ArmParameters theta = arm_parameters(plant);
  const std::array<double, 5> gamma = kDefaultAdaptation;
  SlotineLi sl(model, SlotineLiParams{{gamma, 0.2, 1e-3}, 5.0, Vec2(20.0, 20.0)});
  AdaptiveComputedTorque act(model, AdaptiveComputedTorqueParams{{gamma, 0.2, 1e-3}, 0.5, 0.25, true});
  for (Controller* c : {static_cast<Controller*>(&sl), static_cast<Controller*>(&act)}) {
    const SimulationResult r = run_square(*c, plant, 10);
    REQUIRE_FALSE(r.status.diverged);
    const std::vector<double> max = column(r.iterations, "max_pos_err_m");
    CHECK(max.back() < max.front() / 50.0);
    CHECK_THAT(column(r.iterations, "p4_hat_N_m").back(), WithinRel(theta(3), 0.01));
    CHECK_THAT(column(r.iterations, "p5_hat_N_m").back(), WithinRel(theta(4), 0.01));
  }
}

TEST_CASE("parameter projection: the box and the inertia margin", "[baseline][projection]") {
  const ArmParameters theta0 = arm_parameters(Arm(ArmParams{}));  // 1.2, 0.6, 0.6
  const ParameterProjection proj(theta0, 0.25);
  CHECK(proj.lower() == 0.25 * theta0);
  CHECK(proj.upper() == 4.0 * theta0);
  ArmParameters inside = theta0;
  CHECK_FALSE(proj.project(inside));
  CHECK(inside == theta0);
  ArmParameters out = Eigen::Vector3d(0.01, 100.0, 1.0);
  CHECK(proj.project(out));
  CHECK(out(0) == 0.25 * 1.2);
  CHECK(out(1) == 4.0 * 0.6);
  // p3 = 1 (inside its interval [0.15, 2.4]) would leave p3² > 0.95 p1 p2 = 0.684: lowered to
  // the margin √0.684.
  CHECK_THAT(out(2), WithinRel(std::sqrt(0.95 * 0.3 * 2.4), 1e-15));
  CHECK(proj.contains(out));
  for (double c2 : {-1.0, 0.0, 1.0}) {
    const Mat2 M = mass_matrix_of(out, Vec2(0.0, std::acos(c2)));
    CHECK(M.determinant() >= 0.05 * out(0) * out(1) * (1.0 - 1e-12));
    CHECK(M(1, 1) > 0.0);
  }
  CHECK_THROWS_AS(ParameterProjection(theta0, 1.0), std::invalid_argument);
  CHECK_THROWS_AS(ParameterProjection(Eigen::Vector3d(1.0, 1.0, 1.0), 0.5), std::invalid_argument);  // p3² = p1 p2
}

TEST_CASE("adaptive_ct: projection keeps the estimate in its box under a violent adaptation gain", "[baseline][adaptive_ct][projection]") {
  // Γ = 1e6 throws θ̂ at the bounds; at every control step it must lie in B and M̂ must stay
  // positive definite, and the projection must actually have acted.
  const Arm plant(ArmParams{0.6, 1.6, 1.0, 1.0});
  const Arm model(ArmParams{});
  AdaptiveComputedTorque c(model, AdaptiveComputedTorqueParams{{{1e6, 1e6, 1e6, 0, 0}, 0.5, 1e-3}, 5.0, 2.0, true});
  const SquareTask task(SquareTaskParams{}, plant.params());
  long projected = 0, outside = 0;
  double least_det_margin = 1e300;
  run_closed_loop(plant, c, [&](double t) { return task.joint(t); }, 1e-3, 12.0, [&](const ControlInput& in, const Vec2&) {
    const ArmParameters& th = c.estimate();
    if (!c.projection().contains(th)) ++outside;
    least_det_margin = std::min(least_det_margin, mass_matrix_of(th, in.q).determinant() / (th(0) * th(1)));
    const std::vector<double> sig = test::trace_row(c).values;
    projected += sig.back() != 0.0;
  });
  CHECK(outside == 0);
  CHECK(projected > 0);
  CHECK(least_det_margin >= 0.05 * (1.0 - 1e-12));
  CHECK(c.projection().lower() == 0.5 * arm_parameters(model));
}

TEST_CASE("the controller section builds each baseline from its controller.type", "[baseline]") {
  ExperimentConfig cfg;
  cfg.controller.select("pd");
  CHECK(dynamic_cast<PdController*>(cfg.controller.make(cfg.controller_setting()).get()) != nullptr);
  cfg.controller.select("slotine_li");
  const auto sl = cfg.controller.make(cfg.controller_setting());
  REQUIRE(dynamic_cast<SlotineLi*>(sl.get()) != nullptr);
  CHECK(test::trace_row(*sl).names.front() == "p1_hat_kg_m2");
  CHECK(test::lap_column_names(*sl) == std::vector<std::string>{"p1_hat_kg_m2", "p2_hat_kg_m2", "p3_hat_kg_m2", "param_projections"});
  cfg.controller.select("adaptive_ct");
  cfg.controller.get<AdaptiveCtConfig>().model = ModelChoice::nominal;
  cfg.payload = 1.0;
  const auto act = cfg.controller.make(cfg.controller_setting());
  REQUIRE(dynamic_cast<AdaptiveComputedTorque*>(act.get()) != nullptr);
  CHECK(dynamic_cast<AdaptiveComputedTorque*>(act.get())->estimate()(1) == 0.6);  // nominal m2 L2², no payload
}
