#include "fdcmac/control/forward_cmac.hpp"

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "controller_columns.hpp"

#include "arm_table_4_2.hpp"
#include "forward_cmac_fixture.hpp"

#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/control/forward_cmac_config.hpp"
#include "reference_data.hpp"

using namespace fdcmac;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

using test::input_at;
using test::small_network;
using test::small_params;

using test::kArm;

}  // namespace

TEST_CASE("forward cmac: torque law and epsilon at a fixed state, by hand", "[forward_cmac]") {
  // Fresh networks: Ĉ_M = I and Ĉ_F = 0 (ch. 4.1), so τ = u_w + u_ND. P for G1 = G2 = 0.5·I,
  // Q = I is the reference value; P B = [[1, 0], [0, 1], [3, 0], [0, 3]].
  const Arm model(kArm);
  ForwardCmac c(model, small_params(3));
  const Mat4 P_ref = test::to_matrix(test::reference_values()["lyapunov"][0]["P"]);
  test::check_close(c.lyapunov_p(), P_ref, 1e-12, 1e-14);

  ControlInput in;
  in.ref.q = Vec2(2.5, -1.85);
  in.ref.dq = Vec2(0.05, -0.02);
  in.ref.ddq = Vec2(0.01, 0.03);
  in.q = in.ref.q + Vec2(0.02, -0.01);   // e1
  in.dq = in.ref.dq + Vec2(-0.03, 0.04); // e2
  const Vec2 tau = c.compute(in);

  const double e1a = 0.02, e1b = -0.01, e2a = -0.03, e2b = 0.04;
  const double uw1 = 0.01 - 0.5 * e1a - 0.5 * e2a, uw2 = 0.03 - 0.5 * e1b - 0.5 * e2b;
  const double eps4 = e1a + 3.0 * e2a, eps5 = e1b + 3.0 * e2b;  // zᵀ P B
  const double k = 0.01 * (uw1 * uw1 + uw2 * uw2);              // α ‖u_w‖²
  const double tau1 = uw1 - k * eps4, tau2 = uw2 - k * eps5;
  CHECK_THAT(tau(0), WithinRel(tau1, 1e-12));
  CHECK_THAT(tau(1), WithinRel(tau2, 1e-12));
  const auto& t = c.last_step();
  CHECK_THAT(t.epsilon[0], WithinRel(tau1 * eps4, 1e-12));
  CHECK_THAT(t.epsilon[1], WithinRel(tau2 * eps4 + tau1 * eps5, 1e-12));
  CHECK_THAT(t.epsilon[2], WithinRel(tau2 * eps5, 1e-12));
  CHECK_THAT(t.epsilon[3], WithinRel(eps4, 1e-12));
  CHECK_THAT(t.epsilon[4], WithinRel(eps5, 1e-12));
  // g: the model's M⁻¹ and −M⁻¹V at the measured state (reference entry 1 is at q = (2.5, −1.85)).
  const Mat2 minv = model.inverse_mass_matrix(in.q);
  CHECK_THAT(t.g[0], WithinRel(minv(0, 0), 1e-14));
  CHECK_THAT(t.g[1], WithinRel(minv(0, 1), 1e-14));
  CHECK_THAT(t.g[2], WithinRel(minv(1, 1), 1e-14));
}

TEST_CASE("forward cmac: with the model prior a fresh C_F stands for the model's -M^-1(V + G)", "[forward_cmac]") {
  // Beyond the thesis (controller.cmac_f_prior: model): Ĉ_F = g4,5 + C_F's output. Fresh
  // networks (Ĉ_M = I, output of C_F = 0) and α = 0 give τ = u_w = −Ĉ_F + q̈d − G1 e1 − G2 e2 with
  // Ĉ_F = −M̂⁻¹(V̂ + Ĝ) of a vertical model arm, computed here from Arm's own M and bias.
  ArmParams vertical = kArm;
  vertical.gravity = 9.81;
  const Arm model(vertical);
  ForwardCmacParams p = small_params(3);
  p.alpha = 0.0;
  p.cmac_f_model_prior = true;
  ForwardCmac with_prior(model, p);
  p.cmac_f_model_prior = false;
  ForwardCmac without(model, p);
  ControlInput in;
  in.ref.q = Vec2(2.5, -1.85);
  in.ref.dq = Vec2(0.05, -0.02);
  in.ref.ddq = Vec2(0.01, 0.03);
  in.q = in.ref.q + Vec2(0.02, -0.01);
  in.dq = in.ref.dq + Vec2(-0.03, 0.04);
  const Vec2 feedback = in.ref.ddq - 0.5 * (in.q - in.ref.q) - 0.5 * (in.dq - in.ref.dq);
  const Vec2 cf = -(model.mass_matrix(in.q).inverse() * (model.coriolis_matrix(in.q, in.dq) * in.dq + model.gravity_vector(in.q)));
  const Vec2 tau = with_prior.compute(in);
  CHECK_THAT(tau(0), WithinRel(-cf(0) + feedback(0), 1e-12));
  CHECK_THAT(tau(1), WithinRel(-cf(1) + feedback(1), 1e-12));
  CHECK_THAT(with_prior.forward_model().cmac_f(0), WithinRel(cf(0), 1e-12));
  CHECK(cf.norm() > 1.0);  // the gravity term dominates: the test tells the two apart
  const Vec2 tau0 = without.compute(in);
  CHECK_THAT(tau0(0), WithinRel(feedback(0), 1e-12));
  CHECK_THAT(tau0(1), WithinRel(feedback(1), 1e-12));
  CHECK(without.forward_model().cmac_f.isZero(0.0));
}

TEST_CASE("forward cmac: sum of w̃ᵀη equals zᵀPB(C̃_F + C̃_M τ) (eq. 7.2.0.21–22)", "[forward_cmac]") {
  // With η_i = φ ε_i, w̃_iᵀη_i = (φᵀw̃_i) ε_i = a_i ε_i for any a_i = φᵀw̃_i; the identity pins
  // every index and sign of ε.
  const SquareTask task(SquareTaskParams{}, kArm);
  ForwardCmac c(Arm(kArm), small_params(3));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    const ControlInput in = input_at(task, 0.37 * trial, Vec2(u(rng), u(rng)) * 0.05, Vec2(u(rng), u(rng)) * 0.05);
    c.compute(in);
    const auto& t = c.last_step();
    double a[5];
    for (double& x : a) x = u(rng);
    double lhs = 0.0;
    for (int i = 0; i < 5; ++i) lhs += a[i] * t.epsilon[i];
    Mat2 cm_tilde;
    cm_tilde << a[0], a[1], a[1], a[2];
    const Vec2 cf_tilde(a[3], a[4]);
    const double rhs = t.zPB.dot(cf_tilde + cm_tilde * t.tau);
    CAPTURE(trial, lhs, rhs);
    CHECK_THAT(lhs, WithinAbs(rhs, 1e-15 + 1e-12 * std::abs(rhs)));
  }
}

TEMPLATE_TEST_CASE("forward cmac: with beta = 0 (and gamma = 0) the weights stay fixed", "[forward_cmac]", Arm, ArmDynamics) {
  using As = test::TwoLinkAs<TestType>;
  const SquareTask task(SquareTaskParams{}, kArm);
  ForwardCmacParams p = small_params(3);
  std::fill(p.gains.beta.begin(), p.gains.beta.end(), 0.0);
  std::fill(p.gains.gamma.begin(), p.gains.gamma.end(), 0.0);
  ForwardCmacT<TestType> c(As::model(kArm), As::params(p));
  auto snapshot = [](const Cmac& net) {
    std::vector<double> w;
    for (std::size_t r = 0; r < net.rows(); ++r) {
      for (int j = 0; j < net.outputs(); ++j) w.push_back(net.weight(r, j));
    }
    return w;
  };
  const auto m0 = snapshot(c.cmac_m()), f0 = snapshot(c.cmac_f());
  for (int k = 0; k < 2000; ++k) c.compute(As::input(input_at(task, 0.01 * k, Vec2(0.02, -0.01), Vec2(0.01, 0.0))));
  CHECK(snapshot(c.cmac_m()) == m0);
  CHECK(snapshot(c.cmac_f()) == f0);
}

TEST_CASE("forward cmac: with zero tracking error only the learning term acts, and the networks converge to g", "[forward_cmac]") {
  // q = qd, q̇ = q̇d makes z = 0, so ε = 0 and η = 0: each step is pure supervised learning
  // toward g along the path. Networks: the thesis's ten inputs, default sizes.
  const SquareTask task(SquareTaskParams{}, kArm);
  ForwardCmacParams p;
  p.gains = method_preset(2);  // γ = 1000 on all five columns, ν = 0
  CmacNetworkParams net;
  for (const std::string& name : all_joint_signal_names(2)) {
    const CmacSignal s = *parse_joint_signal(name);
    net.inputs.push_back(s);
    const auto d = default_joint_signal_domain(s, 2);
    net.cmac.inputs.push_back({d.first, d.second, 8});
  }
  p.cmac_m = p.cmac_f = net;
  ForwardCmac c(Arm(kArm), p);
  const int steps_per_lap = 12000;
  double err_first = 0.0, err_last = 0.0;
  for (int lap = 0; lap < 10; ++lap) {
    double sum = 0.0;
    for (int k = 0; k < steps_per_lap; ++k) {
      c.compute(input_at(task, 1e-3 * k));
      const auto& t = c.last_step();
      for (int i = 0; i < 5; ++i) sum += std::pow(t.y[i] - t.g[i], 2);
    }
    const double rms = std::sqrt(sum / steps_per_lap);
    if (lap == 0) err_first = rms;
    err_last = rms;
  }
  // Measured RMS over the five outputs of |y − g|: lap 1 0.250 (from Ĉ_M = I, Ĉ_F = 0), lap 5
  // 0.039, lap 10 0.0267, flattening at the approximation floor of 8 cells per input. The
  // bounds leave a factor of about 2.
  CAPTURE(err_first, err_last);
  CHECK(err_last < 0.05);
  CHECK(err_last < 0.2 * err_first);
}

TEMPLATE_TEST_CASE("forward cmac: an update that would make C_M indefinite is rejected and counted", "[forward_cmac]", Arm,
                   ArmDynamics) {
  using As = test::TwoLinkAs<TestType>;
  const SquareTask task(SquareTaskParams{}, kArm);
  ForwardCmacParams p = small_params(1);
  p.gains.beta = {1e4, 1e4, 1e4, 1.0, 1.0};  // a huge state-error step on C_M
  std::fill(p.gains.nu.begin(), p.gains.nu.end(), 0.0);
  ForwardCmacT<TestType> c(As::model(kArm), As::params(p));
  const auto in = As::input(input_at(task, 2.0, Vec2(0.5, -0.5), Vec2(0.2, 0.2)));
  c.compute(in);
  const auto first = c.last_step();
  // The predicted Ĉ_M = I + ‖φ‖²·Tc·β·ε: check independently that it is indefinite.
  const double s = first.phi_m_sq * 1e-3 * 1e4;
  Mat2 next;
  next << 1.0 + s * first.epsilon[0], s * first.epsilon[1], s * first.epsilon[1], 1.0 + s * first.epsilon[2];
  REQUIRE(Eigen::SelfAdjointEigenSolver<Mat2>(next).eigenvalues()(0) < p.pd_floor);
  CHECK(first.rejected);
  CHECK(c.projection_rejections() == 1);
  // C_M was left untouched: at the same input it still outputs I.
  c.compute(in);
  const auto& second = c.last_step();
  CHECK(second.y[0] == 1.0);
  CHECK(second.y[1] == 0.0);
  CHECK(second.y[2] == 1.0);
  // C_F did learn (it is never projected).
  CHECK(second.y[3] != 0.0);
  const std::vector<double> lap = test::take_lap_row(c).values;
  CHECK(lap[0] == 2.0);  // both steps rejected this lap
}

namespace {

// Replays the controller's update on a plain dense table: w ← (1 − c)w for every row (or for
// the active rows), then w[row_l] += φ_l d, with d = Tc β (ε + γ (g − y)) from last_step().
struct BruteForceTable {
  std::vector<std::vector<double>> w;  // [row][output]
  BruteForceTable(std::size_t rows, int outputs, const std::vector<double>& init) : w(rows, init) {
    (void)outputs;
  }
  double output(const CmacActivation& a, int j) const {
    double y = 0.0;
    for (int l = 0; l < a.count; ++l) y += a.phi[static_cast<std::size_t>(l)] * w[a.row[static_cast<std::size_t>(l)]][static_cast<std::size_t>(j)];
    return y;
  }
  void step(const CmacActivation& a, int j, double decay, double delta, bool active_only) {
    if (active_only) {
      std::vector<std::uint32_t> seen;
      for (int l = 0; l < a.count; ++l) {
        const std::uint32_t r = a.row[static_cast<std::size_t>(l)];
        if (std::find(seen.begin(), seen.end(), r) != seen.end()) continue;
        seen.push_back(r);
        w[r][static_cast<std::size_t>(j)] *= 1.0 - decay;
      }
    } else {
      for (auto& row : w) row[static_cast<std::size_t>(j)] *= 1.0 - decay;
    }
    for (int l = 0; l < a.count; ++l) w[a.row[static_cast<std::size_t>(l)]][static_cast<std::size_t>(j)] += a.phi[static_cast<std::size_t>(l)] * delta;
  }
};

void check_leakage_against_brute_force(bool active_only) {
  const SquareTask task(SquareTaskParams{}, kArm);
  ForwardCmacParams p = small_params(1);  // ν = 0.5 on every column: leakage everywhere
  p.leakage_active_only = active_only;
  p.pd_floor = 1e-6;
  ForwardCmac c(Arm(kArm), p);
  CmacParams mp = p.cmac_m.cmac, fp = p.cmac_f.cmac;
  mp.outputs = 3;
  fp.outputs = 2;
  Cmac am(mp), af(fp);  // the same deterministic activations as the controller's networks
  BruteForceTable bm(am.rows(), 3, {1.0, 0.0, 1.0}), bf(af.rows(), 2, {0.0, 0.0});
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const double tc = p.control_period;
  int rejected = 0;
  for (int k = 0; k < 3000; ++k) {
    const ControlInput in = input_at(task, 0.004 * k, Vec2(u(rng), u(rng)) * 0.05, Vec2(u(rng), u(rng)) * 0.3);
    c.compute(in);
    const auto& t = c.last_step();
    CmacActivation a_m, a_f;
    const double xm[2] = {in.q(0), in.q(1)};
    am.activate(xm, a_m);
    af.activate(xm, a_f);
    for (int j = 0; j < 3; ++j) REQUIRE_THAT(bm.output(a_m, j), WithinAbs(t.y[static_cast<std::size_t>(j)], 1e-12));
    for (int j = 0; j < 2; ++j) REQUIRE_THAT(bf.output(a_f, j), WithinAbs(t.y[static_cast<std::size_t>(3 + j)], 1e-12));
    for (int i = 0; i < 5; ++i) {
      const double d = tc * p.gains.beta[static_cast<std::size_t>(i)] *
                       (t.epsilon[static_cast<std::size_t>(i)] + p.gains.gamma[static_cast<std::size_t>(i)] * (t.g[static_cast<std::size_t>(i)] - t.y[static_cast<std::size_t>(i)]));
      const double decay = tc * p.gains.beta[static_cast<std::size_t>(i)] * p.gains.nu[static_cast<std::size_t>(i)];
      if (i < 3) {
        if (!t.rejected) bm.step(a_m, i, decay, d, active_only);
      } else {
        bf.step(a_f, i - 3, decay, d, active_only);
      }
    }
    rejected += t.rejected ? 1 : 0;
  }
  double worst = 0.0;
  for (std::size_t r = 0; r < am.rows(); ++r) {
    for (int j = 0; j < 3; ++j) worst = std::max(worst, std::abs(c.cmac_m().weight(r, j) - bm.w[r][static_cast<std::size_t>(j)]));
    for (int j = 0; j < 2; ++j) worst = std::max(worst, std::abs(c.cmac_f().weight(r, j) - bf.w[r][static_cast<std::size_t>(j)]));
  }
  CAPTURE(active_only, rejected, worst);
  // Rounding only: measured 5.1e-15 for the lazy whole-table scale, 0 for active rows.
  CHECK(worst < 5e-14);
}

}  // namespace

TEST_CASE("forward cmac: whole-table leakage in O(Q) equals brute-force decay of every row", "[forward_cmac]") {
  check_leakage_against_brute_force(false);
}

TEST_CASE("forward cmac: active-row leakage equals its brute-force version", "[forward_cmac]") {
  check_leakage_against_brute_force(true);
}

namespace {

ExperimentConfig method_config(int method, int laps) {
  ExperimentConfig c;
  c.iterations = laps;
  c.controller.select("forward_cmac");
  ForwardCmacConfig& f = c.controller.get<ForwardCmacConfig>();
  f.method = method;
  const ForwardCmacGains g = method_preset(method);
  f.beta = five_columns(g.beta);
  f.nu = five_columns(g.nu);
  f.gamma = five_columns(g.gamma);
  c.output.trace_iterations = {1};
  return c;
}

double at(const Table& t, std::size_t row, const std::string& col) {
  const std::size_t c = t.column(col);
  REQUIRE(c < t.columns.size());
  return t.at(row, c);
}

}  // namespace

TEST_CASE("forward cmac: method 3 learns — lap error falls over a short run", "[forward_cmac][sim]") {
  const ExperimentResult r = run_experiment(method_config(3, 10));
  REQUIRE_FALSE(r.simulation.status.diverged);
  const Table& it = r.simulation.iterations;
  // Measured (default sizes): max position error 9.6 mm in lap 1, 2.9 mm in lap 10 (×3.3);
  // rms ‖Ĉ_M − M⁻¹‖ 0.28 → 0.032. Ĉ_M is supervised by g = M⁻¹ (no payload), so it must
  // approach it; bounds leave a factor ~1.5 of margin.
  CHECK(at(it, 9, "max_pos_err_m") < at(it, 0, "max_pos_err_m") / 2.0);
  CHECK(at(it, 9, "rms_q_err_2_rad") < at(it, 0, "rms_q_err_2_rad") / 1.5);
  CHECK(at(it, 9, "rms_cmac_m_err") < at(it, 0, "rms_cmac_m_err") / 5.0);
  CHECK(at(it, 9, "rms_model_est_err") < 1e-12);  // g is exact without payload
}

TEST_CASE("forward cmac: method 2 tracks the model estimate g with both networks", "[forward_cmac][sim]") {
  const ExperimentResult r = run_experiment(method_config(2, 10));
  REQUIRE_FALSE(r.simulation.status.diverged);
  const Table& it = r.simulation.iterations;
  // Measured: rms ‖Ĉ_M − M⁻¹‖ 0.28 (lap 1) → 0.029 (lap 10); ‖Ĉ_F − (−M⁻¹V)‖ 1.0e-3 → 6.1e-4.
  CHECK(at(it, 9, "rms_cmac_m_err") < 0.05);
  CHECK(at(it, 9, "rms_cmac_m_err") < at(it, 0, "rms_cmac_m_err") / 5.0);
  CHECK(at(it, 9, "rms_cmac_f_err") < at(it, 0, "rms_cmac_f_err"));
}

TEST_CASE("forward cmac: a diverging run ends in a recorded status with finite rows", "[forward_cmac][sim]") {
  // Nonlinear damping α‖u_w‖² at α = 10⁶ is far too stiff for a 1 ms zero-order hold: |τ|
  // explodes within a few steps (measured: diverged at t = 4 ms).
  ExperimentConfig c = method_config(3, 3);
  c.controller.get<ForwardCmacConfig>().alpha = 1e6;
  const ExperimentResult r = run_experiment(c);
  CHECK(r.simulation.status.diverged);
  CHECK_FALSE(r.simulation.status.reason.empty());
  const Table& it = r.simulation.iterations;
  for (double v : it.values) CHECK(std::isfinite(v));
}

TEST_CASE("forward cmac: Fig 5.3's term norms by hand, per network's columns", "[forward_cmac]") {
  // Columns 0..2 (C_M) and 3..4 (C_F): ‖φ‖·‖ε‖ and ‖φ‖·‖γ(g − y)‖ with Σφ² = 0.25 (‖φ‖ = 0.5)
  // and 0.16 (‖φ‖ = 0.4), from a 3-4-12 and a 6-8 triangle: ‖(3, 4, 12)‖ = 13, ‖(6, 8)‖ = 10.
  const double epsilon[5] = {3.0, -4.0, 12.0, 6.0, -8.0};
  const double gamma[5] = {2.0, 2.0, 2.0, 0.5, 0.5};
  const double g[5] = {1.5, 0.0, 6.0, 12.0, 0.0};
  const double y[5] = {0.0, 2.0, 0.0, 0.0, 16.0};  // γ(g − y) = (3, −4, 12, 6, −8)
  CHECK(eta_term_norm(0.25, epsilon, 0, 3) == 6.5);
  CHECK(learning_term_norm(0.25, gamma, g, y, 0, 3) == 6.5);
  CHECK_THAT(eta_term_norm(0.16, epsilon, 3, 5), WithinRel(4.0, 1e-15));
  CHECK_THAT(learning_term_norm(0.16, gamma, g, y, 3, 5), WithinRel(4.0, 1e-15));
  const ForwardCmacTermNorms n = forward_cmac_term_norms({epsilon, g, y, gamma, 3, 5, 0.25, 0.16, false});
  CHECK(n.eta_m == 6.5);
  CHECK(n.learning_m == 6.5);
  CHECK(n.eta_f == eta_term_norm(0.16, epsilon, 3, 5));
  CHECK(n.learning_f == learning_term_norm(0.16, gamma, g, y, 3, 5));
}
