// Iterative learning control (control/ilc.hpp, ilc_filter.hpp): the Q-filters' zero phase and
// gain against their closed forms, and the learning law's lap-to-lap error contraction against
// the lifted plant of a double integrator computed here, independently of the controller.
#include <cmath>
#include <filesystem>
#include <map>
#include <utility>
#include <memory>
#include <sstream>
#include <algorithm>
#include <vector>

#include <catch2/catch.hpp>

#include "fdcmac/control/ilc.hpp"
#include "fdcmac/control/ilc_filter.hpp"
#include "robot_files.hpp"
#include "test_util.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;

namespace {

constexpr double kIlcPi = 3.14159265358979323846;

// A unit impulse at the middle of a lap of n samples, filtered.
VecX ilc_impulse_response(const QFilterSpec& q, Eigen::Index n) {
  VecX x = VecX::Zero(n);
  x(n / 2) = 1.0;
  apply_q_filter(q, x);
  return x;
}

// cos(2π c i / n + φ): c whole periods per lap.
VecX ilc_cosine(Eigen::Index n, int c, double phase) {
  VecX x(n);
  for (Eigen::Index i = 0; i < n; ++i) x(i) = std::cos(2.0 * kIlcPi * c * static_cast<double>(i) / static_cast<double>(n) + phase);
  return x;
}

// One joint, M = m (kg·m²), no bias or gravity: q̈ = τ/m, a double integrator.
class DoubleIntegrator final : public ArmDynamics {
 public:
  explicit DoubleIntegrator(double m) : m_(m) {}
  int joints() const override { return 1; }
  std::string source() const override { return "double integrator"; }
  MatX mass_matrix(const VecX&) const override { return MatX::Constant(1, 1, m_); }
  VecX coriolis_centrifugal(const VecX&, const VecX&) const override { return VecX::Zero(1); }
  VecX gravity(const VecX&) const override { return VecX::Zero(1); }
  Eigen::Isometry3d tool_pose(const VecX&) const override { return Eigen::Isometry3d::Identity(); }
  MatX jacobian(const VecX&) const override { return MatX::Zero(6, 1); }
  VecX jacobian_dot_times_dq(const VecX&, const VecX&) const override { return VecX::Zero(6); }
  std::unique_ptr<ArmDynamics> with_payload(double) const override { return std::make_unique<DoubleIntegrator>(m_); }

 private:
  double m_;
};

struct Lap {
  VecX e, de;  // ε = qd − q, ε̇ = q̇d − q̇ at every control step
};

// `laps` ILC trials on the double integrator, each from the reference's initial state (the reset
// of the ILC setting), ZOH at Tc integrated exactly: x_{j+1} = [1 T; 0 1] x_j + [T²/2m; T/m] τ_j.
std::vector<Lap> ilc_trials(IlcControllerT<ArmDynamics>& c, double m, double tc, int steps, int laps) {
  std::vector<Lap> out;
  auto ref = [tc](int j) {
    const double t = j * tc, w = 2.0;
    return JointReferenceT<VecX>{VecX::Constant(1, std::sin(w * t)), VecX::Constant(1, w * std::cos(w * t)),
                           VecX::Constant(1, -w * w * std::sin(w * t))};
  };
  for (int k = 0; k < laps; ++k) {
    double q = ref(0).q(0), v = ref(0).dq(0);
    Lap lap{VecX(steps), VecX(steps)};
    for (int j = 0; j < steps; ++j) {
      ControlInputT<ArmDynamics> in;
      in.t = j * tc;
      in.q = VecX::Constant(1, q);
      in.dq = VecX::Constant(1, v);
      in.ref = ref(j);
      lap.e(j) = in.ref.q(0) - q;
      lap.de(j) = in.ref.dq(0) - v;
      const double tau = c.compute(in)(0);
      q += tc * v + tc * tc / (2.0 * m) * tau;
      v += tc / m * tau;
    }
    out.push_back(lap);
    c.start_lap();
  }
  return out;
}

IlcParams pd_ilc(double kp, double kv, double gp, double gd, int shift) {
  IlcParams p;
  p.feedback = IlcFeedback::pd;
  p.kp = VecX::Constant(1, kp);
  p.kv = VecX::Constant(1, kv);
  p.feedforward = false;
  p.learning_p = VecX::Constant(1, gp);
  p.learning_d = VecX::Constant(1, gd);
  p.shift_steps = shift;
  return p;
}

}  // namespace

TEST_CASE("ilc Q-filter: symmetric impulse response, DC gain 1", "[ilc]") {
  const QFilterSpec filters[] = {{QFilterKind::moving_average, 7, 0.0}, {QFilterKind::butterworth, 0, 0.02}};
  for (const QFilterSpec& q : filters) {
    const Eigen::Index n = 401;
    const VecX h = ilc_impulse_response(q, n);
    for (Eigen::Index i = 1; i <= n / 2; ++i) CHECK(h(n / 2 + i) == Approx(h(n / 2 - i)).margin(1e-15));
    CHECK(h.sum() == Approx(1.0).epsilon(1e-12));  // a constant passes unchanged
  }
  // The moving average's response is the box of 2m + 1 samples of 1/(2m + 1).
  const VecX box = ilc_impulse_response({QFilterKind::moving_average, 7, 0.0}, 401);
  for (Eigen::Index i = 0; i < 401; ++i) CHECK(box(i) == Approx(std::abs(i - 200) <= 7 ? 1.0 / 15.0 : 0.0).margin(1e-15));
}

TEST_CASE("ilc Q-filter: a sinusoid passes scaled by the closed-form gain, without phase shift", "[ilc]") {
  const Eigen::Index n = 1000;
  for (int c : {1, 5, 20, 60}) {
    CAPTURE(c);
    const double w = 2.0 * kIlcPi * c / static_cast<double>(n);  // rad/sample
    const double phase = 0.7;
    const VecX x = ilc_cosine(n, c, phase);
    // Moving average, m = 10: the Dirichlet kernel.
    VecX ma = x;
    apply_q_filter({QFilterKind::moving_average, 10, 0.0}, ma);
    const double dirichlet = std::sin(21.0 * w / 2.0) / (21.0 * std::sin(w / 2.0));
    CHECK((ma - dirichlet * x).cwiseAbs().maxCoeff() < 1e-12);
    // Butterworth forward-backward, fc = 0.01 cycles/sample: |H|² of the prewarped 2nd order.
    VecX bw = x;
    apply_q_filter({QFilterKind::butterworth, 0, 0.01}, bw);
    const double r = std::tan(w / 2.0) / std::tan(kIlcPi * 0.01);
    const double gain = 1.0 / (1.0 + r * r * r * r);
    CHECK((bw - gain * x).cwiseAbs().maxCoeff() < 1e-12);
  }
}

TEST_CASE("ilc: P-type learning contracts the first error sample by 1 − γ·T²/(2m) per lap", "[ilc]") {
  // With δ = 1 step the lifted map is lower triangular; its first row's only term is the first
  // Markov parameter CB = T²/(2m) of q, so ε_{k+1}(1) = (1 − γ T²/(2m)) ε_k(1) whatever the feedback.
  const double m = 2.0, tc = 0.01, gamma = 20000.0;
  IlcControllerT<ArmDynamics> c(std::make_unique<DoubleIntegrator>(m), pd_ilc(30.0, 8.0, gamma, 0.0, 1));
  const std::vector<Lap> laps = ilc_trials(c, m, tc, 100, 6);
  const double factor = 1.0 - gamma * tc * tc / (2.0 * m);  // 0.5
  for (std::size_t k = 1; k < laps.size(); ++k) {
    CAPTURE(k);
    REQUIRE(std::abs(laps[k - 1].e(1)) > 1e-12);
    CHECK(laps[k].e(1) == Approx(factor * laps[k - 1].e(1)).epsilon(1e-9));
  }
}

TEST_CASE("ilc: PD-type learning follows the lifted closed loop ε_{k+1} = (I − P L) ε_k", "[ilc]") {
  // The lifted plant P from the feed-forward u to (ε, ε̇) over the lap, built here from the
  // closed loop's Markov parameters: x_{j+1} = A x_j + B u_j, A = Ad − Bd K.
  const double m = 1.5, tc = 0.01, kp = 40.0, kv = 9.0, gp = 300.0, gd = 20.0;
  const int n = 80, shift = 2;
  IlcControllerT<ArmDynamics> c(std::make_unique<DoubleIntegrator>(m), pd_ilc(kp, kv, gp, gd, shift));
  const std::vector<Lap> laps = ilc_trials(c, m, tc, n, 5);
  Eigen::Matrix2d ad;
  ad << 1.0, tc, 0.0, 1.0;
  const Eigen::Vector2d bd(tc * tc / (2.0 * m), tc / m);
  const Eigen::Matrix2d a = ad - bd * Eigen::RowVector2d(kp, kv);
  MatX pq = MatX::Zero(n, n), pv = MatX::Zero(n, n);
  Eigen::Vector2d markov = bd;  // A^{j−1−i} B
  for (int d = 1; d < n; ++d, markov = a * markov) {
    for (int i = 0; i + d < n; ++i) {
      pq(i + d, i) = markov(0);
      pv(i + d, i) = markov(1);
    }
  }
  MatX shifted = MatX::Zero(n, n);  // (S ε)(j) = ε((j + δ) mod n)
  for (int j = 0; j < n; ++j) shifted(j, (j + shift) % n) = 1.0;
  for (std::size_t k = 1; k < laps.size(); ++k) {
    CAPTURE(k);
    const VecX du = gp * shifted * laps[k - 1].e + gd * shifted * laps[k - 1].de;  // u_k − u_{k−1}
    const VecX e = laps[k - 1].e - pq * du;    // ε decreases by what u adds to q
    const VecX de = laps[k - 1].de - pv * du;
    const double scale = laps[k - 1].e.cwiseAbs().maxCoeff();
    CHECK((laps[k].e - e).cwiseAbs().maxCoeff() < 1e-9 * scale);
    CHECK((laps[k].de - de).cwiseAbs().maxCoeff() < 1e-8 * laps[k - 1].de.cwiseAbs().maxCoeff());
  }
}

TEST_CASE("ilc: bad keys exit 2 with the location and write nothing", "[ilc][cli]") {
  test::TempDir dir("ilc-bad");
  struct Case {
    const char* what;
    const char* controller;
    const char* message;
  };
  const Case cases[] = {
      {"shift off the control grid", "controller: {type: ilc, learning_shift: 0.0015}\n",
       "bad.yaml:3:41: controller.learning_shift: expected a whole number of control periods (0.001 s), got 0.0015 s"},
      {"cutoff above Nyquist", "controller: {type: ilc, q_cutoff: 600}\n",
       "bad.yaml:3:35: controller.q_cutoff: expected a cutoff below the Nyquist frequency 1/(2 Tc) = 500 Hz, got 600 Hz"},
      {"key of the other filter", "controller: {type: ilc, q_filter: moving_average, q_cutoff: 5}\n",
       "bad.yaml:3:61: controller.q_cutoff: expected no `q_cutoff` with q_filter `moving_average`"},
      {"window off the grid", "controller: {type: ilc, q_filter: moving_average, q_half_window: 0.0105}\n",
       "bad.yaml:3:66: controller.q_half_window: expected a whole number of control periods (0.001 s), got 0.0105 s"},
      {"negative learning gain", "controller: {type: ilc, learning_d: -1}\n", "bad.yaml:3:37: controller.learning_d: expected a number >= 0"},
      {"unknown feedback", "controller: {type: ilc, feedback: lqr}\n", "controller.feedback: expected one of computed_torque, pd"},
  };
  for (const Case& c : cases) {
    CAPTURE(c.what);
    const std::string config = dir.file("bad.yaml");
    test::write_text(config, std::string("iterations: 2\nsim: {dt: 0.001, control_period: 0.001}\n") + c.controller);
    const std::string out = dir.file("out");
    const auto r = test::run_cli("run \"" + config + "\" --out \"" + out + "\"", dir);
    CHECK(r.status == 2);
    CHECK_THAT(r.output, Contains(c.message));
    CHECK_FALSE(std::filesystem::exists(out));
  }
}

// The lap rows of a run's iterations.csv, each as column -> text.
std::vector<std::map<std::string, std::string>> ilc_laps(const std::string& path) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(test::read_text(path));
  for (std::string line; std::getline(in, line);) {
    rows.emplace_back();
    std::istringstream cells(line);
    for (std::string cell; std::getline(cells, cell, ',');) rows.back().push_back(cell);
  }
  std::vector<std::map<std::string, std::string>> out;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    out.emplace_back();
    for (std::size_t j = 0; j < rows[0].size() && j < rows[i].size(); ++j) out.back()[rows[0][j]] = rows[i][j];
  }
  return out;
}

// Runs `yaml` (a sweep of controller.type over ilc and computed_torque, named `name`) and reads
// both runs' lap rows: {ilc, computed_torque}.
std::pair<std::vector<std::map<std::string, std::string>>, std::vector<std::map<std::string, std::string>>> ilc_and_ct_laps(
    const test::TempDir& dir, const std::string& name, const std::string& yaml) {
  const std::string config = dir.file(name + ".yaml");
  test::write_text(config, "name: " + name + "\n" + yaml + "sweep: {controller.type: [ilc, computed_torque]}\n");
  const auto r = test::run_cli("run \"" + config + "\" --out \"" + dir.file("out") + "\" --quiet", dir);
  INFO(r.output);
  REQUIRE(r.status == 0);
  const std::string out = dir.file("out/" + name);
  return {ilc_laps(out + "/type=ilc/iterations.csv"), ilc_laps(out + "/type=computed_torque/iterations.csv")};
}

TEST_CASE("ilc: on the two-link square lap 1 is computed torque to the bit, then the error falls", "[ilc][cli]") {
  // A 1 kg payload the nominal model does not have; the default learning gains (docs/ilc.md).
  test::TempDir dir("ilc-run");
  const auto [ilc, ct] = ilc_and_ct_laps(dir, "ilc",
                                         "iterations: 10\narm: {payload: 1.0}\n"
                                         "controller: {type: ilc, model: nominal, gain: 0.5}\n"
                                         "output: {trace_iterations: [1], trace_stride: 1000}\n");
  REQUIRE(ilc.size() == 10);
  REQUIRE(ct.size() == 10);
  CHECK(ilc[0].at("rms_ilc_ff_Nm") == "0");  // u_1 = 0
  for (const char* column : {"rms_pos_err_m", "max_pos_err_m", "rms_tau_1_Nm", "rms_tau_2_Nm"}) {
    CAPTURE(column);
    CHECK(ilc[0].at(column) == ct[0].at(column));
  }
  CHECK(std::stod(ilc[1].at("rms_ilc_ff_Nm")) > 0.0);
  // Computed torque does not learn: its lap error stays; ILC's falls below a quarter of lap 1's.
  CHECK(std::stod(ct[9].at("max_pos_err_m")) > 0.9 * std::stod(ct[0].at("max_pos_err_m")));
  CHECK(std::stod(ilc[9].at("max_pos_err_m")) < 0.25 * std::stod(ilc[0].at("max_pos_err_m")));
}

TEST_CASE("ilc: the same law on an arm from a description, lap 1 computed torque to rounding", "[ilc][cli]") {
  // ComputedTorqueT<ArmDynamics> sums the acceleration's terms in another order than the two-link law (which
  // ilc follows to the bit): lap 1 agrees to rounding.
  test::TempDir dir("ilc-chain");
  const auto [ilc, ct] = ilc_and_ct_laps(
      dir, "chain",
      "iterations: 2\narm: {description: \"" + test::robot("three_link_planar.urdf") + "\", payload: 1.0}\n"
      "joint_task: {from: [0.3, -0.8, 0.5], to: [1.2, -1.6, 1.1], dwell: 1.0}\n"
      "task: {section_time: 0.5}\n"
      "controller: {type: ilc, model: nominal, gain: 5, learning_p: [0.5, 0.3, 0.1], learning_d: 0.1}\n"
      "output: {trace_iterations: [1], trace_stride: 1000}\n");
  REQUIRE(ilc.size() == 2);
  REQUIRE(ct.size() == 2);
  for (const char* column : {"max_pos_err_m", "rms_tau_1_Nm", "rms_tau_3_Nm"}) {
    CAPTURE(column);
    CHECK(std::stod(ilc[0].at(column)) == Approx(std::stod(ct[0].at(column))).epsilon(1e-12));
    CHECK(std::stod(ilc[1].at(column)) != Approx(std::stod(ct[1].at(column))).epsilon(1e-6));  // u acts from lap 2
  }
  CHECK_THAT(test::read_text(dir.file("out/chain/type=ilc/trace.csv")), Contains("ilc_ff_3_Nm"));
}
