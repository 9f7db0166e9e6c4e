#include "fdcmac/control/forward_cmac.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <random>
#include <stdexcept>
#include <vector>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "arm_table_4_2.hpp"
#include "constant_arm.hpp"
#include "controller_columns.hpp"
#include "forward_cmac_fixture.hpp"
#include "reference_data.hpp"

#include "fdcmac/control/forward_cmac_config.hpp"
#include "fdcmac/control/lyapunov.hpp"
#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/model/arm.hpp"
#include "fdcmac/task/square_task.hpp"

using namespace fdcmac;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

using test::input_at;
using test::small_network;
using test::small_params;

using test::kArm;

}  // namespace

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

// The forward CMAC on n joints (lib/fdcmac/control/forward_cmac*, cmac_signal.*) and
// the 2n×2n error system (control/lyapunov): against ForwardCmac on the two-link arm, a hand
// computation on three joints, closed-form P, the projection, and the errors.
using namespace fdcmac;
using test::ConstantArm;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

// The two-link closed form behind ArmDynamics, for these tests only: M and V + G from Arm.
class TwoLinkArm final : public ArmDynamics {
 public:
  explicit TwoLinkArm(const ArmParams& p) : arm_(p) {}
  int joints() const override { return 2; }
  std::string source() const override { return "two-link closed form (test)"; }
  MatX mass_matrix(const VecX& q) const override { return arm_.mass_matrix(Vec2(q)); }
  VecX coriolis_centrifugal(const VecX& q, const VecX& dq) const override { return arm_.coriolis_vector(Vec2(q), Vec2(dq)); }
  VecX gravity(const VecX& q) const override { return arm_.gravity_vector(Vec2(q)); }
  Eigen::Isometry3d tool_pose(const VecX&) const override { return Eigen::Isometry3d::Identity(); }
  MatX jacobian(const VecX&) const override { return MatX::Zero(6, 2); }
  VecX jacobian_dot_times_dq(const VecX&, const VecX&) const override { return VecX::Zero(6); }
  std::unique_ptr<ArmDynamics> with_payload(double) const override { return std::make_unique<TwoLinkArm>(arm_.params()); }

 private:
  Arm arm_;
};


std::shared_ptr<const ArmDynamics> constant_arm(int n) {
  MatX m = MatX::Zero(n, n);
  VecX bias(n);
  for (int i = 0; i < n; ++i) {
    m(i, i) = 2.0 + i;
    bias(i) = 1.0 + i;
  }
  return std::make_shared<ConstantArm>(m, bias);
}

// Method 3 with the default networks of n joints.
ForwardCmacParamsT<ArmDynamics> default_params(int n) {
  ForwardCmacParamsT<ArmDynamics> p;
  p.joints = n;
  p.gains = method_preset(3, n);
  p.cmac_m = p.cmac_f = default_network_params(n);
  return p;
}

ForwardCmacParamsT<ArmDynamics> as_n(const ForwardCmacParams& p) { return test::TwoLinkAs<ArmDynamics>::params(p); }
ControlInputT<ArmDynamics> as_n(const ControlInput& in) { return test::TwoLinkAs<ArmDynamics>::input(in); }

// Relative difference, against a floor for values near 0.
double rel_diff(double a, double b) { return std::abs(a - b) / std::max({std::abs(a), std::abs(b), 1e-3}); }

// Runs both controllers on the same open-loop inputs (the square's reference with a slowly
// turning offset) and returns the largest relative difference of τ, ε, g and y over the run.
double largest_difference(const ForwardCmacParams& p, const ArmParams& arm, int steps) {
  ForwardCmac two(Arm(arm), p);
  ForwardCmacT<ArmDynamics> n(std::make_shared<TwoLinkArm>(arm), as_n(p));
  const SquareTask task(SquareTaskParams{}, arm);
  double worst = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double t = 1e-3 * k;
    const ControlInput in = test::input_at(task, t, Vec2(0.05 * std::sin(3 * t), -0.04 * std::cos(2 * t)),
                                           Vec2(0.02 * std::cos(t), 0.03 * std::sin(5 * t)));
    const Vec2 tau2 = two.compute(in);
    const VecX taun = n.compute(as_n(in));
    for (int i = 0; i < 2; ++i) worst = std::max(worst, rel_diff(tau2(i), taun(i)));
    const auto& a = two.last_step();
    const auto& b = n.last_step();
    for (std::size_t c = 0; c < 5; ++c) {
      worst = std::max({worst, rel_diff(a.epsilon[c], b.epsilon[c]), rel_diff(a.g[c], b.g[c]), rel_diff(a.y[c], b.y[c])});
    }
    REQUIRE(a.rejected == b.rejected);
  }
  CHECK(two.projection_rejections() == n.projection_rejections());
  return worst;
}

// Three joints off a reference by small errors e1 = kHandE1, e2 = kHandE2: the by-hand cases.
const Eigen::Vector3d kHandE1(0.02, -0.01, 0.015), kHandE2(-0.03, 0.04, 0.01);
ControlInputT<ArmDynamics> hand_input() {
  ControlInputT<ArmDynamics> in;
  in.ref.q = Eigen::Vector3d(0.3, -0.4, 1.1);
  in.ref.dq = Eigen::Vector3d(0.05, -0.02, 0.1);
  in.ref.ddq = Eigen::Vector3d(0.01, 0.03, -0.02);
  in.q = in.ref.q + kHandE1;
  in.dq = in.ref.dq + kHandE2;
  return in;
}

// Three joints far off a fast reference: a step the projection has to act on.
ControlInputT<ArmDynamics> large_error_input() {
  ControlInputT<ArmDynamics> in;
  in.ref.q = Eigen::Vector3d(0.3, -0.4, 1.1);
  in.ref.dq = Eigen::Vector3d(0.5, -0.2, 0.1);
  in.ref.ddq = Eigen::Vector3d(0.1, 0.3, -0.2);
  in.q = in.ref.q + Eigen::Vector3d(0.2, 0.2, -0.3);
  in.dq = in.ref.dq + Eigen::Vector3d(0.5, -0.5, 0.4);
  return in;
}

}  // namespace

TEST_CASE("forward cmac: joint signal names parse, print and index in the two-link order", "[forward_cmac]") {
  for (const char* name : {"q3", "dq6d", "ddq2d", "q3d", "dq1", "q12"}) {
    const auto s = parse_joint_signal(name);
    REQUIRE(s);
    CHECK(joint_signal_name(*s) == name);
  }
  CHECK(parse_joint_signal("dq6d")->kind == CmacSignalKind::dqd);
  CHECK(parse_joint_signal("dq6d")->joint == 6);
  CHECK(parse_joint_signal("ddq2d")->kind == CmacSignalKind::ddqd);
  for (const char* bad : {"q0", "q", "qq1", "dq01", "ddq2", "q1dd", "x1", "q-1", "d1"}) {
    CAPTURE(bad);
    CHECK_FALSE(parse_joint_signal(bad));
  }
  // n = 2: the thesis's ten signals in its order (ch. 7.1), with SPEC §5's domains.
  const std::vector<std::string> thesis{"q1", "q2", "dq1", "dq2", "q1d", "q2d", "dq1d", "dq2d", "ddq1d", "ddq2d"};
  CHECK(all_joint_signal_names(2) == thesis);
  for (std::size_t i = 0; i < thesis.size(); ++i) CHECK(joint_signal_index(*parse_joint_signal(thesis[i]), 2) == static_cast<int>(i));
  const auto domain2 = [](const char* name) { return default_joint_signal_domain(*parse_joint_signal(name), 2); };
  for (const char* name : {"q1", "q1d"}) CHECK(domain2(name) == std::pair<double, double>(0.0, M_PI));
  for (const char* name : {"q2", "q2d"}) CHECK(domain2(name) == std::pair<double, double>(-M_PI, 0.0));
  for (const char* name : {"dq1", "dq2", "dq1d", "dq2d", "ddq1d", "ddq2d"}) CHECK(domain2(name) == std::pair<double, double>(-1.0, 1.0));
  CHECK(all_joint_signal_names(3).size() == 15);
  CHECK(default_joint_signal_names(3).size() == 15);  // 5n ≤ 16 inputs
  const std::vector<std::string> six = default_joint_signal_names(6);
  CHECK(six == std::vector<std::string>{"q1", "q2", "q3", "q4", "q5", "q6", "dq1", "dq2", "dq3", "dq4", "dq5", "dq6"});
  CHECK(default_joint_signal_domain({CmacSignalKind::q, 4}, 6) == std::pair<double, double>(-M_PI, M_PI));
  CHECK(default_joint_signal_domain({CmacSignalKind::ddqd, 4}, 6) == std::pair<double, double>(-1.0, 1.0));
}

TEST_CASE("forward cmac: C_M columns are the upper triangle row by row", "[forward_cmac]") {
  CHECK(cmac_m_outputs(2) == 3);
  CHECK(cmac_m_outputs(6) == 21);
  // n = 3: (1,1) (1,2) (1,3) (2,2) (2,3) (3,3).
  int expected = 0;
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) CHECK(upper_triangle_index(i, j, 3) == expected++);
  }
  CHECK(upper_triangle_index(5, 5, 6) == 20);
}

TEST_CASE("forward cmac: method presets are Table 4.1's per network", "[forward_cmac]") {
  for (int method = 1; method <= 3; ++method) {
    // Table 4.1's five columns (β, ν, γ per method; ν4,5 = 0.01 for method 3 [E10]).
    const std::array<std::array<double, 5>, 3> beta{{{0.5, 0.5, 0.5, 1.0, 1.0}, {0.05, 0.05, 0.05, 0.05, 0.05}, {0.05, 0.05, 0.05, 5.0, 5.0}}};
    const std::array<std::array<double, 5>, 3> nu{{{0.5, 0.5, 0.5, 0.5, 0.5}, {0.0, 0.0, 0.0, 0.0, 0.0}, {0.0, 0.0, 0.0, 0.01, 0.01}}};
    const std::array<std::array<double, 5>, 3> gamma{{{0.0, 0.0, 0.0, 0.0, 0.0}, {1000.0, 1000.0, 1000.0, 1000.0, 1000.0}, {1000.0, 1000.0, 1000.0, 0.0, 0.0}}};
    const auto m = static_cast<std::size_t>(method - 1);
    const ForwardCmacGains five{{beta[m].begin(), beta[m].end()}, {nu[m].begin(), nu[m].end()}, {gamma[m].begin(), gamma[m].end()}};
    const ForwardCmacGains two = method_preset(method, 2);
    REQUIRE(two.beta.size() == 5);
    CHECK(method_preset(method).beta == two.beta);  // two joints by default
    for (std::size_t c = 0; c < 5; ++c) {
      CHECK(two.beta[c] == five.beta[c]);
      CHECK(two.nu[c] == five.nu[c]);
      CHECK(two.gamma[c] == five.gamma[c]);
    }
    const ForwardCmacGains six = method_preset(method, 6);
    REQUIRE(six.beta.size() == 27);
    CHECK(six.beta[20] == five.beta[0]);
    CHECK(six.beta[21] == five.beta[3]);
    CHECK(six.nu[26] == five.nu[4]);
  }
  CHECK_THROWS_AS(method_preset(4, 3), std::invalid_argument);
  CHECK_THROWS_AS(method_preset(3, 8), std::invalid_argument);
}

TEST_CASE("forward cmac: 2n x 2n Lyapunov P in closed form and with a rounding-level residual", "[forward_cmac][lyapunov]") {
  // G1 = a·I, G2 = b·I, Q = I decouple into n copies of A1 = [[0, 1], [−a, −b]], whose P solves
  //   −2a p12 = −1,  p11 − a p22 − b p12 = 0,  2 p12 − 2 b p22 = −1.
  const double a = 0.7, b = 1.3;
  const double p12 = 1.0 / (2.0 * a), p22 = (2.0 * p12 + 1.0) / (2.0 * b), p11 = a * p22 + b * p12;
  for (int n : {1, 3, 6, 7}) {
    CAPTURE(n);
    const MatX A = error_dynamics_matrix(a * MatX::Identity(n, n), b * MatX::Identity(n, n));
    const MatX P = solve_continuous_lyapunov(A, MatX::Identity(2 * n, 2 * n));
    MatX expected = MatX::Zero(2 * n, 2 * n);
    for (int i = 0; i < n; ++i) {
      expected(i, i) = p11;
      expected(i, n + i) = expected(n + i, i) = p12;
      expected(n + i, n + i) = p22;
    }
    CHECK((P - expected).norm() <= 1e-12 * expected.norm());
    const MatX B = error_input_matrix(n);
    CHECK(B.rows() == 2 * n);
    CHECK(B.topRows(n).isZero(0.0));
    CHECK(B.bottomRows(n) == MatX::Identity(n, n));
  }
  // Random SPD gains (A is then Hurwitz: ë + G2ė + G1e = 0 with the energy ½ėᵀė + ½eᵀG1e).
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n : {3, 6}) {
    CAPTURE(n);
    MatX r1(n, n), r2(n, n), rq(2 * n, 2 * n);
    for (Eigen::Index i = 0; i < r1.size(); ++i) r1(i) = u(rng), r2(i) = u(rng);
    for (Eigen::Index i = 0; i < rq.size(); ++i) rq(i) = u(rng);
    const MatX G1 = r1 * r1.transpose() + 0.5 * MatX::Identity(n, n), G2 = r2 * r2.transpose() + 0.5 * MatX::Identity(n, n);
    const MatX Q = rq * rq.transpose() + MatX::Identity(2 * n, 2 * n);
    const MatX A = error_dynamics_matrix(G1, G2);
    CHECK(A.topLeftCorner(n, n).isZero(0.0));
    CHECK(A.topRightCorner(n, n) == MatX::Identity(n, n));
    CHECK(A.bottomLeftCorner(n, n) == -G1);
    CHECK(A.bottomRightCorner(n, n) == -G2);
    const MatX P = solve_continuous_lyapunov(A, Q);
    const double residual = (A.transpose() * P + P * A + Q).norm();
    CHECK(residual <= 1e-12 * (A.norm() * P.norm() + Q.norm()));
    CHECK((P - P.transpose()).norm() == 0.0);
    CHECK(Eigen::SelfAdjointEigenSolver<MatX>(P).eigenvalues().minCoeff() > 0.0);
  }
  // The two-link form of B is the n = 2 assembly, exactly.
  CHECK(MatX(error_input_matrix()) == error_input_matrix(2));
  CHECK_THROWS_AS(error_dynamics_matrix(MatX::Identity(3, 3), MatX::Identity(2, 2)), std::invalid_argument);
}

TEST_CASE("forward cmac: on the two-link arm its torques and weight steps are ForwardCmac's to 1e-12", "[forward_cmac]") {
  // Same inputs, same parameters: τ, ε, g and the network outputs y of every step agree to
  // rounding (M⁻¹ and τ come from LLᵀ/LDLᵀ here, from the 2×2 adjugate there), so the weights
  // the two have learnt agree too (y is read from them each step).
  ArmParams arm;
  SECTION("method 3, the small dense networks") {
    CHECK(largest_difference(test::small_params(3), arm, 3000) <= 1e-12);
  }
  SECTION("method 1 and 2, vertical arm, model prior, active leakage") {
    // Method 1 learns C_M from the state error alone, and its Ĉ_M grows ill-conditioned: the two
    // solves' rounding, amplified by κ(Ĉ_M), reaches 1e-10 relative (measured 1.0e-10).
    arm.gravity = 9.81;
    for (int method : {1, 2}) {
      CAPTURE(method);
      ForwardCmacParams p = test::small_params(method);
      p.cmac_f_model_prior = true;
      p.leakage_active_only = true;
      CHECK(largest_difference(p, arm, 2000) <= (method == 1 ? 1e-9 : 1e-12));
    }
  }
  SECTION("the issue-16 options and C_M's model prior, vertical arm") {
    arm.gravity = 9.81;
    for (int variant = 0; variant < 5; ++variant) {
      CAPTURE(variant);
      ForwardCmacParams p = test::small_params(variant == 4 ? 1 : 3);
      p.cmac_m_model_prior = variant == 0 || variant == 4;
      p.cmac_f_model_prior = variant == 0;
      if (variant == 1) p.projection = CmacMProjection::invertible;
      if (variant == 4) p.projection = CmacMProjection::none;
      if (variant == 2) p.cmac_f_supervision = CmacFSupervision::printed_sign;
      if (variant == 3) p.cmac_f_supervision = CmacFSupervision::printed_target;
      CHECK(largest_difference(p, arm, 2000) <= (variant == 4 ? 1e-9 : 1e-12));
    }
  }
  SECTION("the default hashed networks of all ten signals, and every robust option") {
    ForwardCmacParams p;
    CmacNetworkParams net;
    for (const std::string& name : all_joint_signal_names(2)) {
      const CmacSignal s = *parse_joint_signal(name);
      net.inputs.push_back(s);
      const auto d = default_joint_signal_domain(s, 2);
      net.cmac.inputs.push_back({d.first, d.second, 8});
    }
    p.cmac_m = p.cmac_f = net;
    p.cmac_m.robust = RobustUpdateParams{0.5, 0.01, 2.0};
    p.cmac_f.robust = RobustUpdateParams{0.2, 0.0, 0.0};
    CHECK(largest_difference(p, arm, 2000) <= 1e-12);
  }
}

namespace {

// The by-hand case on each arm kind: the thesis arm (its reference P, its M⁻¹ at the measured
// state), and three joints on a constant model (M = diag(2, 3, 4), V + G = (1, 2, 3)).
template <class Model>
struct HandCase;

template <>
struct HandCase<Arm> {
  static ForwardCmac controller() { return ForwardCmac(Arm(kArm), small_params(3)); }
  static Vec2 e1() { return Vec2(0.02, -0.01); }
  static Vec2 e2() { return Vec2(-0.03, 0.04); }
  static ControlInput input() {
    ControlInput in;
    in.ref.q = Vec2(2.5, -1.85);
    in.ref.dq = Vec2(0.05, -0.02);
    in.ref.ddq = Vec2(0.01, 0.03);
    in.q = in.ref.q + e1();
    in.dq = in.ref.dq + e2();
    return in;
  }
  // P for G1 = G2 = 0.5·I, Q = I is the reference value; g: the model's M⁻¹ at the measured
  // state (reference entry 1 is at q = (2.5, −1.85)).
  static void check_model(const ForwardCmac& c, const ControlInput& in) {
    const Mat4 P_ref = test::to_matrix(test::reference_values()["lyapunov"][0]["P"]);
    test::check_close(c.lyapunov_p(), P_ref, 1e-12, 1e-14);
    const auto& t = c.last_step();
    const Mat2 minv = Arm(kArm).inverse_mass_matrix(in.q);
    CHECK_THAT(t.g[0], WithinRel(minv(0, 0), 1e-14));
    CHECK_THAT(t.g[1], WithinRel(minv(0, 1), 1e-14));
    CHECK_THAT(t.g[2], WithinRel(minv(1, 1), 1e-14));
  }
};

template <>
struct HandCase<ArmDynamics> {
  static ForwardCmacT<ArmDynamics> controller() { return ForwardCmacT<ArmDynamics>(constant_arm(3), default_params(3)); }
  static Eigen::Vector3d e1() { return kHandE1; }
  static Eigen::Vector3d e2() { return kHandE2; }
  static ControlInputT<ArmDynamics> input() { return hand_input(); }
  static void check_model(const ForwardCmacT<ArmDynamics>& c, const ControlInputT<ArmDynamics>& /*in*/) {
    const auto& s = c.last_step();
    // g: M⁻¹ = diag(1/2, 1/3, 1/4), −M⁻¹(V + G) = −(1/2, 2/3, 3/4).
    const double g[9] = {0.5, 0.0, 0.0, 1.0 / 3.0, 0.0, 0.25, -0.5, -2.0 / 3.0, -0.75};
    for (int k = 0; k < 9; ++k) CHECK_THAT(s.g[static_cast<std::size_t>(k)], WithinAbs(g[k], 1e-15));
    const double y[9] = {1, 0, 0, 1, 0, 1, 0, 0, 0};  // Σφ = 1 to rounding
    for (int k = 0; k < 9; ++k) CHECK_THAT(s.y[static_cast<std::size_t>(k)], WithinAbs(y[k], 1e-15));
    // The view the recorder scores: Ĉ_M's and g's upper triangles, Ĉ_F and g's C_F part.
    const ForwardModelViewT<ArmDynamics>& view = c.forward_model();
    REQUIRE(view.joints() == 3);
    for (int k = 0; k < 6; ++k) {
      CHECK_THAT(view.cmac_minv(k), WithinAbs(y[k], 1e-15));
      CHECK_THAT(view.model_minv(k), WithinAbs(g[k], 1e-15));
    }
    for (int i = 0; i < 3; ++i) {
      CHECK_THAT(view.cmac_f(i), WithinAbs(0.0, 1e-15));
      CHECK_THAT(view.model_f(i), WithinAbs(g[6 + i], 1e-15));
    }
    CHECK(c.shares_activation());
    CHECK_FALSE(c.fault());
  }
};

}  // namespace

TEMPLATE_TEST_CASE("forward cmac: torque law, epsilon and g at a fixed state, by hand", "[forward_cmac]", Arm, ArmDynamics) {
  // Fresh networks: Ĉ_M = I and Ĉ_F = 0 (ch. 4.1), so τ = u_w + u_ND. G1 = G2 = 0.5·I and Q = I
  // give per joint p11 = 2, p12 = 1, p22 = 3 (the closed form above), so
  // ε_F,i = (BᵀPz)_i = e1_i + 3 e2_i, and α = 0.01.
  using Case = HandCase<TestType>;
  auto c = Case::controller();
  const auto in = Case::input();
  const auto e1 = Case::e1(), e2 = Case::e2();
  const auto tau = c.compute(in);
  const int n = static_cast<int>(e1.size());
  std::vector<double> uw(static_cast<std::size_t>(n)), eps(uw), t(uw);
  double sq = 0.0;
  for (int i = 0; i < n; ++i) {
    const std::size_t u = static_cast<std::size_t>(i);
    uw[u] = in.ref.ddq(i) - 0.5 * e1(i) - 0.5 * e2(i);
    eps[u] = e1(i) + 3.0 * e2(i);  // zᵀ P B
    sq += uw[u] * uw[u];
  }
  for (std::size_t i = 0; i < t.size(); ++i) t[i] = uw[i] - 0.01 * sq * eps[i];  // α ‖u_w‖²
  for (int i = 0; i < n; ++i) CHECK_THAT(tau(i), WithinRel(t[static_cast<std::size_t>(i)], 1e-12));
  const auto& s = c.last_step();
  // C_M's columns, the upper triangle row by row: (1,1) (1,2) … (n,n); then C_F's n.
  std::size_t k = 0;
  for (std::size_t i = 0; i < t.size(); ++i) {
    for (std::size_t j = i; j < t.size(); ++j, ++k) {
      const double em = i == j ? t[i] * eps[i] : t[j] * eps[i] + t[i] * eps[j];
      CHECK_THAT(s.epsilon[k], WithinRel(em, 1e-12));
    }
  }
  for (std::size_t i = 0; i < eps.size(); ++i) CHECK_THAT(s.epsilon[k + i], WithinRel(eps[i], 1e-12));
  Case::check_model(c, in);
}

TEST_CASE("forward cmac: a step that would make C_M indefinite is rejected and counted", "[forward_cmac]") {
  ForwardCmacParamsT<ArmDynamics> p = default_params(3);
  p.gains = method_preset(1, 3);
  std::fill(p.gains.beta.begin(), p.gains.beta.begin() + 6, 1e4);  // a huge state-error step on C_M
  std::fill(p.gains.nu.begin(), p.gains.nu.end(), 0.0);
  ForwardCmacT<ArmDynamics> c(constant_arm(3), p);
  ControlInputT<ArmDynamics> in = large_error_input();
  c.compute(in);
  const auto first = c.last_step();
  // The predicted Ĉ_M = I + Σφ²·Tc·β·ε (no leakage): check independently that it is indefinite.
  const double s = first.phi_m_sq * 1e-3 * 1e4;
  Eigen::Matrix3d next = Eigen::Matrix3d::Identity();
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) {
      next(i, j) += s * first.epsilon[static_cast<std::size_t>(upper_triangle_index(i, j, 3))];
      next(j, i) = next(i, j);
    }
  }
  REQUIRE(Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(next).eigenvalues()(0) < p.pd_floor);
  CHECK(first.rejected);
  CHECK(c.projection_rejections() == 1);
  c.compute(in);
  const auto& second = c.last_step();
  const double identity[6] = {1, 0, 0, 1, 0, 1};
  for (int k = 0; k < 6; ++k) CHECK(second.y[static_cast<std::size_t>(k)] == first.y[static_cast<std::size_t>(k)]);
  for (int k = 0; k < 6; ++k) CHECK_THAT(second.y[static_cast<std::size_t>(k)], WithinAbs(identity[k], 1e-15));
  CHECK(second.y[6] != 0.0);  // C_F learnt: it is never projected
  // A small step is accepted.
  std::fill(p.gains.beta.begin(), p.gains.beta.begin() + 6, 0.5);
  ForwardCmacT<ArmDynamics> small(constant_arm(3), p);
  small.compute(in);
  CHECK_FALSE(small.last_step().rejected);
}

TEST_CASE("forward cmac: inputs naming a joint beyond the arm and sizes of another n are rejected", "[forward_cmac]") {
  ForwardCmacParamsT<ArmDynamics> p = default_params(6);
  p.cmac_f.inputs.back() = *parse_joint_signal("q7");
  CHECK_THROWS_WITH(ForwardCmacT<ArmDynamics>(constant_arm(6), p), Contains("cmac_f input 'q7' names joint 7, but the arm has 6 joints"));
  p.cmac_f = default_network_params(6);
  CHECK_NOTHROW(ForwardCmacT<ArmDynamics>(constant_arm(6), p));
  CHECK_THROWS_WITH(ForwardCmacT<ArmDynamics>(constant_arm(3), p), Contains("has 3 joints, the controller 6"));
  ForwardCmacParamsT<ArmDynamics> g = p;
  g.G1 = MatX::Identity(2, 2);
  CHECK_THROWS_WITH(ForwardCmacT<ArmDynamics>(constant_arm(6), g), Contains("G1 must be 6x6 for a 6-joint arm, got 2x2"));
  g = p;
  g.lyapunov_q = MatX::Identity(6, 6);
  CHECK_THROWS_WITH(ForwardCmacT<ArmDynamics>(constant_arm(6), g), Contains("lyapunov_q must be 12x12"));
  g = p;
  g.gains.beta.pop_back();
  CHECK_THROWS_WITH(ForwardCmacT<ArmDynamics>(constant_arm(6), g), Contains("27 columns"));
  g = p;
  g.G1 = -MatX::Identity(6, 6);
  CHECK_THROWS_AS(ForwardCmacT<ArmDynamics>(constant_arm(6), g), std::domain_error);
  g = p;
  g.joints = 8;
  CHECK_THROWS_WITH(ForwardCmacT<ArmDynamics>(constant_arm(6), g), Contains("joints must be 1 … 7, got 8"));
  ForwardCmacT<ArmDynamics> c(constant_arm(6), p);
  ControlInputT<ArmDynamics> in;
  in.q = in.dq = in.ref.q = in.ref.dq = in.ref.ddq = VecX::Zero(5);
  CHECK_THROWS_AS(c.compute(in), std::invalid_argument);
}

TEST_CASE("forward cmac: method 3 on six joints keeps C_M positive definite and stays finite", "[forward_cmac]") {
  // Open loop on a smooth reference with a decaying offset: nothing goes non-finite, and Ĉ_M at
  // each step's input keeps λ_min ≥ pd_floor. (The projection guarantees that only at the input
  // it checked; here the inputs move slowly and C_M learns toward the model's M⁻¹ ≻ 0.14·I.)
  const ForwardCmacParamsT<ArmDynamics> p = default_params(6);
  ForwardCmacT<ArmDynamics> c(constant_arm(6), p);
  ControlInputT<ArmDynamics> in;
  in.q.resize(6);
  in.dq.resize(6);
  in.ref.q.resize(6);
  in.ref.dq.resize(6);
  in.ref.ddq.resize(6);
  for (int k = 0; k < 2000; ++k) {
    const double t = 1e-3 * k;
    for (int i = 0; i < 6; ++i) {
      const double w = 1.0 + 0.2 * i;
      in.ref.q(i) = 0.5 * std::sin(w * t);
      in.ref.dq(i) = 0.5 * w * std::cos(w * t);
      in.ref.ddq(i) = -0.5 * w * w * std::sin(w * t);
      in.q(i) = in.ref.q(i) + 0.1 * std::exp(-t) * std::cos(i + t);
      in.dq(i) = in.ref.dq(i) - 0.1 * std::exp(-t) * std::sin(i + t);
    }
    const VecX tau = c.compute(in);
    REQUIRE(tau.allFinite());
    const auto& s = c.last_step();
    MatX cm(6, 6);
    for (int i = 0; i < 6; ++i) {
      for (int j = i; j < 6; ++j) cm(i, j) = cm(j, i) = s.y[static_cast<std::size_t>(upper_triangle_index(i, j, 6))];
    }
    REQUIRE(Eigen::SelfAdjointEigenSolver<MatX>(cm).eigenvalues().minCoeff() >= p.pd_floor * (1 - 1e-9));
  }
  CHECK_FALSE(c.fault());
}

TEST_CASE("forward cmac: with C_M's model prior fresh networks give Ĉ_M = M̂⁻¹ exactly and computed torque's τ", "[forward_cmac]") {
  // M full and SPD, bias b = V + G. Both priors, fresh networks (weights 0): Ĉ_M = M⁻¹,
  // Ĉ_F = −M⁻¹b, so τ = M(u_w + u_ND) with u_w = M⁻¹b + q̈d − G1 e1 − G2 e2, i.e. computed
  // torque b + M(q̈d − 0.5 e1 − 0.5 e2) plus M·u_ND.
  Eigen::Matrix3d m;
  m << 2.0, 0.3, 0.1, 0.3, 3.0, 0.2, 0.1, 0.2, 4.0;
  const Eigen::Vector3d b(1.0, 2.0, 3.0);
  ForwardCmacParamsT<ArmDynamics> p = default_params(3);
  p.cmac_m_model_prior = p.cmac_f_model_prior = true;
  ForwardCmacT<ArmDynamics> c(std::make_shared<ConstantArm>(m, b), p);
  const Eigen::Vector3d e1 = kHandE1, e2 = kHandE2;
  ControlInputT<ArmDynamics> in = hand_input();
  const VecX tau = c.compute(in);
  const Eigen::Matrix3d minv = m.inverse();  // the adjugate, not the controller's LLᵀ
  const auto& s = c.last_step();
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) {
      const auto k = static_cast<std::size_t>(upper_triangle_index(i, j, 3));
      CHECK_THAT(s.y[k], WithinAbs(minv(i, j), 1e-15));
      CHECK(s.y[k] == s.g[k]);  // the network adds exactly 0
    }
  }
  const Eigen::Vector3d uw = minv * b + in.ref.ddq - 0.5 * e1 - 0.5 * e2;
  const Eigen::Vector3d eps = e1 + 3.0 * e2;  // BᵀPz for G1 = G2 = 0.5·I, Q = I
  const Eigen::Vector3d expected = m * (uw - 0.01 * uw.squaredNorm() * eps);
  for (int i = 0; i < 3; ++i) CHECK_THAT(tau(i), WithinRel(expected(i), 1e-12));
  // Computed torque's part, without u_ND, is b + M(q̈d − 0.5 e1 − 0.5 e2).
  const Eigen::Vector3d ct = b + m * (in.ref.ddq - 0.5 * e1 - 0.5 * e2);
  CHECK((m * uw - ct).norm() < 1e-12);
}

TEST_CASE("forward cmac: projection none and invertible admit the steps pd rejects", "[forward_cmac]") {
  // The huge state-error step of the test above: indefinite (pd rejects it). With `none` it is
  // applied; with `invertible` it is applied iff |det| of the predicted Ĉ_M ≥ pd_floor³.
  ForwardCmacParamsT<ArmDynamics> p = default_params(3);
  p.gains = method_preset(1, 3);
  std::fill(p.gains.beta.begin(), p.gains.beta.begin() + 6, 1e4);
  std::fill(p.gains.nu.begin(), p.gains.nu.end(), 0.0);
  ControlInputT<ArmDynamics> in = large_error_input();
  for (CmacMProjection mode : {CmacMProjection::positive_definite, CmacMProjection::invertible, CmacMProjection::none}) {
    p.projection = mode;
    ForwardCmacT<ArmDynamics> c(constant_arm(3), p);
    c.compute(in);
    const auto first = c.last_step();
    const double s = first.phi_m_sq * 1e-3 * 1e4;
    Eigen::Matrix3d next = Eigen::Matrix3d::Identity();
    for (int i = 0; i < 3; ++i) {
      for (int j = i; j < 3; ++j) {
        next(i, j) += s * first.epsilon[static_cast<std::size_t>(upper_triangle_index(i, j, 3))];
        next(j, i) = next(i, j);
      }
    }
    const double lmin = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(next).eigenvalues()(0);
    REQUIRE(lmin < 0.0);
    const bool expected = mode == CmacMProjection::positive_definite ||
                          (mode == CmacMProjection::invertible && std::abs(next.determinant()) < std::pow(p.pd_floor, 3));
    CHECK(first.rejected == expected);
    c.compute(in);
    CHECK((c.last_step().y[0] == first.y[0]) == expected);  // applied: Ĉ_M moved
  }
}

TEST_CASE("forward cmac: printed_target supervises C_F with +M̂⁻¹(V + G), learning_until freezes the weights", "[forward_cmac]") {
  ForwardCmacParamsT<ArmDynamics> p = default_params(3);
  p.cmac_f_supervision = CmacFSupervision::printed_target;
  p.learning_until = 1;
  ForwardCmacT<ArmDynamics> c(constant_arm(3), p);
  ControlInputT<ArmDynamics> in;
  in.ref.q = Eigen::Vector3d(0.3, -0.4, 1.1);
  in.ref.dq = in.ref.ddq = Eigen::Vector3d(0.1, 0.1, 0.1);
  in.q = in.ref.q + Eigen::Vector3d(0.02, -0.01, 0.015);
  in.dq = in.ref.dq;
  c.start_lap();  // lap 1: learning
  c.compute(in);
  const auto& s = c.last_step();
  // M = diag(2, 3, 4), V + G = (1, 2, 3): g_F = −(1/2, 2/3, 3/4); the printed target is its negative.
  const double target[3] = {0.5, 2.0 / 3.0, 0.75};
  for (int i = 0; i < 3; ++i) {
    CHECK_THAT(s.target[static_cast<std::size_t>(6 + i)], WithinAbs(target[i], 1e-15));
    CHECK(s.g[static_cast<std::size_t>(6 + i)] == -s.target[static_cast<std::size_t>(6 + i)]);
  }
  c.compute(in);
  const std::vector<double> learnt = c.last_step().y;
  CHECK(learnt[0] != 1.0);  // C_M moved in lap 1
  c.start_lap();  // lap 2: frozen
  c.compute(in);
  const std::vector<double> frozen = c.last_step().y;
  c.compute(in);
  CHECK(c.last_step().y == frozen);
  CHECK(c.last_step().phi_m_sq == 0.0);
}
