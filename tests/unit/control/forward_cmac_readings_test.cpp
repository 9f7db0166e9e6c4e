// The forward CMAC's options for readings of the thesis that it leaves open or prints
// differently (issue 16): the projection of C_M (ch. 4.1 as printed, [E8]) and the sign of C_F's
// supervision (eq. 5.2.0.4–5 as printed, [E3]), each against a hand computation; and the lap
// means of Fig 5.3's terms that claim C2 reads when no trace is stored.
#include "fdcmac/control/forward_cmac.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "controller_columns.hpp"
#include "arm_table_4_2.hpp"
#include "forward_cmac_fixture.hpp"

using namespace fdcmac;
using Catch::Matchers::WithinRel;
using test::input_at;
using test::small_params;

namespace {

using test::kArm;

// Method 1 with a huge state-error step on C_M, no leakage: one step moves Ĉ_M far from I.
ForwardCmacParams big_cm_step(CmacMProjection projection, double beta_m) {
  ForwardCmacParams p = small_params(1);
  p.gains.beta = {beta_m, beta_m, beta_m, 1.0, 1.0};
  std::fill(p.gains.nu.begin(), p.gains.nu.end(), 0.0);
  p.projection = projection;
  return p;
}

// The Ĉ_M a fresh network (Ĉ_M = I) would take after one step of scale s = ‖φ‖²·Tc·β:
// I + s·[[ε1, ε2], [ε2, ε3]] (ν = γ = 0).
Mat2 next_cm(const ForwardCmac::StepTerms& t, double s) {
  Mat2 next;
  next << 1.0 + s * t.epsilon[0], s * t.epsilon[1], s * t.epsilon[1], 1.0 + s * t.epsilon[2];
  return next;
}

}  // namespace

TEST_CASE("forward cmac readings: the invertible projection accepts an indefinite invertible C_M that pd rejects", "[forward_cmac]") {
  const SquareTask task(SquareTaskParams{}, kArm);
  const ControlInput in = input_at(task, 2.0, Vec2(0.5, -0.5), Vec2(0.2, 0.2));
  const double beta = 1e4, tc = 1e-3;
  ForwardCmac pd(Arm(kArm), big_cm_step(CmacMProjection::positive_definite, beta));
  ForwardCmac inv(Arm(kArm), big_cm_step(CmacMProjection::invertible, beta));
  ForwardCmac none(Arm(kArm), big_cm_step(CmacMProjection::none, beta));
  pd.compute(in);
  inv.compute(in);
  none.compute(in);
  const auto first = inv.last_step();
  const Mat2 next = next_cm(first, first.phi_m_sq * tc * beta);
  const double floor = 1e-2;  // ForwardCmacParams' default pd_floor
  // Independently: the step makes Ĉ_M indefinite but leaves it far from singular.
  REQUIRE(Eigen::SelfAdjointEigenSolver<Mat2>(next).eigenvalues()(0) < 0.0);
  REQUIRE(std::abs(next.determinant()) > floor * floor);
  CHECK(pd.last_step().rejected);
  CHECK_FALSE(first.rejected);
  CHECK_FALSE(none.last_step().rejected);
  CHECK(inv.projection_rejections() == 0);
  // The step was applied: at the same input C_M now outputs the predicted matrix.
  inv.compute(in);
  none.compute(in);
  for (ForwardCmac* c : {&inv, &none}) {
    const auto& y = c->last_step().y;
    CHECK_THAT(y[0], WithinRel(next(0, 0), 1e-12));
    CHECK_THAT(y[1], WithinRel(next(0, 1), 1e-12));
    CHECK_THAT(y[2], WithinRel(next(1, 1), 1e-12));
  }
  const auto& pd_y = (pd.compute(in), pd.last_step().y);
  CHECK(pd_y[0] == 1.0);  // rejected: still I
  CHECK(pd_y[1] == 0.0);
  CHECK(pd_y[2] == 1.0);
}

TEST_CASE("forward cmac readings: the invertible projection rejects a step onto a singular C_M", "[forward_cmac]") {
  // det(I + sE) = 1 + s·tr E + s²·det E, E = [[ε1, ε2], [ε2, ε3]]: choose β so that s is a root.
  const SquareTask task(SquareTaskParams{}, kArm);
  const ControlInput in = input_at(task, 2.0, Vec2(0.5, -0.5), Vec2(0.2, 0.2));
  const double tc = 1e-3;
  ForwardCmac probe(Arm(kArm), big_cm_step(CmacMProjection::invertible, 1.0));
  probe.compute(in);  // ε and ‖φ‖² of the first step do not depend on β (Ĉ_M = I, Ĉ_F = 0)
  const auto t = probe.last_step();
  const double tr = t.epsilon[0] + t.epsilon[2], det = t.epsilon[0] * t.epsilon[2] - t.epsilon[1] * t.epsilon[1];
  REQUIRE(tr * tr - 4.0 * det > 0.0);
  double s = (-tr + std::sqrt(tr * tr - 4.0 * det)) / (2.0 * det);  // a root
  if (s <= 0.0) s = (-tr - std::sqrt(tr * tr - 4.0 * det)) / (2.0 * det);
  REQUIRE(s > 0.0);
  const double beta = s / (t.phi_m_sq * tc);
  REQUIRE(std::abs(next_cm(t, s).determinant()) < 1e-8);
  ForwardCmac inv(Arm(kArm), big_cm_step(CmacMProjection::invertible, beta));
  inv.compute(in);
  CHECK(inv.last_step().rejected);
  ForwardCmac none(Arm(kArm), big_cm_step(CmacMProjection::none, beta));
  none.compute(in);
  CHECK_FALSE(none.last_step().rejected);
}

TEST_CASE("forward cmac readings: C_F's supervision with the corrected sign, the printed sign and the printed target", "[forward_cmac]") {
  // z = 0 (q = qd, q̇ = q̇d): ε = 0, so only the learning term moves C_F. Method 2 has ν = 0, so
  // at a fixed input each step is y ← y + k·(target − y) (corrected, printed_target) or
  // y ← y − k·(g − y) (printed_sign), k = ‖φ_F‖²·Tc·β·γ. From y0 = 0, two steps:
  //   corrected       y2 = g·(2k − k²)
  //   printed_sign    y2 = −g·(2k + k²)
  //   printed_target  y2 = −g·(2k − k²)   (target −g)
  const SquareTask task(SquareTaskParams{}, kArm);
  const ControlInput in = input_at(task, 2.0);
  const double tc = 1e-3;
  auto y_after_two_steps = [&](CmacFSupervision sign, ForwardCmac::StepTerms& first) {
    ForwardCmacParams p = small_params(2);
    p.cmac_f_supervision = sign;
    ForwardCmac c(Arm(kArm), p);
    c.compute(in);
    first = c.last_step();
    c.compute(in);
    c.compute(in);
    return c.last_step();
  };
  ForwardCmac::StepTerms f_corr, f_sign, f_target;
  const auto corr = y_after_two_steps(CmacFSupervision::corrected, f_corr);
  const auto sign = y_after_two_steps(CmacFSupervision::printed_sign, f_sign);
  const auto target = y_after_two_steps(CmacFSupervision::printed_target, f_target);
  REQUIRE(f_corr.epsilon[3] == 0.0);
  REQUIRE(f_corr.epsilon[4] == 0.0);
  const ForwardCmacGains k2 = method_preset(2);
  const double k = f_corr.phi_f_sq * tc * k2.beta[3] * k2.gamma[3];
  REQUIRE(k > 0.0);
  REQUIRE(k < 1.0);
  for (int j = 3; j < 5; ++j) {
    const double g = f_corr.g[j];
    REQUIRE(std::abs(g) > 1e-6);
    CHECK_THAT(corr.y[j], WithinRel(g * (2 * k - k * k), 1e-10));
    CHECK_THAT(sign.y[j], WithinRel(-g * (2 * k + k * k), 1e-10));
    CHECK_THAT(target.y[j], WithinRel(-g * (2 * k - k * k), 1e-10));
    CHECK(target.target[j] == -g);  // the printed target +M̂⁻¹V
    CHECK(corr.target[j] == g);
  }
  // C_M is supervised the same way under every reading.
  for (int j = 0; j < 3; ++j) {
    CHECK(sign.y[j] == corr.y[j]);
    CHECK(target.y[j] == corr.y[j]);
  }
}

TEST_CASE("forward cmac readings: the lap means of Fig 5.3's terms are the means of the traced terms", "[forward_cmac]") {
  const SquareTask task(SquareTaskParams{}, kArm);
  ForwardCmac c(Arm(kArm), small_params(2));
  auto value = [](const test::ColumnRow& row, const std::string& name) {
    for (std::size_t i = 0; i < row.names.size(); ++i) {
      if (row.names[i] == name) return row.values[i];
    }
    FAIL("no column " << name);
    return 0.0;
  };
  double eta = 0.0, learning = 0.0;
  const int steps = 7;
  for (int k = 0; k < steps; ++k) {
    c.compute(input_at(task, 0.3 * k, Vec2(0.01 * k, -0.02), Vec2(0.003, 0.001 * k)));
    const test::ColumnRow row = test::trace_row(c);
    eta += value(row, "eta_norm_cm");
    learning += value(row, "learning_norm_cm");
  }
  REQUIRE(eta > 0.0);
  REQUIRE(learning > 0.0);
  const test::ColumnRow lap = test::take_lap_row(c);
  CHECK_THAT(value(lap, "mean_eta_norm_cm"), WithinRel(eta / steps, 1e-12));
  CHECK_THAT(value(lap, "mean_learning_norm_cm"), WithinRel(learning / steps, 1e-12));
  // start_lap() restarts the sums.
  CHECK(value(test::take_lap_row(c), "mean_eta_norm_cm") == 0.0);
}
