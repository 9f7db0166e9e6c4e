// The forward-model score (sim/forward_model_score.*) on both arm model types: the hand values of
// the two-link closed form through Arm and through the same arm as a chain (TwoLinkDynamics),
// and on three joints the column names and a score that is zero when the view holds the truth;
// on two joints the controller's model estimate taken as the truth only where it is the truth.
#include "fdcmac/sim/forward_model_score.hpp"

#include <cmath>
#include <memory>
#include <utility>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "fdcmac/control/forward_cmac.hpp"
#include "fdcmac/io/column_sink.hpp"
#include "fdcmac/model/two_link_dynamics.hpp"

#include "constant_arm.hpp"

using namespace fdcmac;
using test::ConstantArm;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

// The lap row of `score` after its declaration pass.
template <class Score>
std::vector<double> lap_row(const Score& score) {
  Table t;
  ColumnSink sink(t);
  sink.begin_declaration();
  score.lap_columns(sink);
  sink.end_row();
  score.lap_columns(sink);
  sink.end_row();
  return t.values;
}

// The trace row (names and values) of `score`.
template <class Score>
Table trace_row(const Score& score) {
  Table t;
  ColumnSink sink(t);
  sink.begin_declaration();
  score.trace_columns(sink);
  sink.end_row();
  score.trace_columns(sink);
  sink.end_row();
  return t;
}

// The two-link arm of Table 4.2 as each model type, and its vectors.
template <class Model>
struct TwoLink;
template <>
struct TwoLink<Arm> {
  Arm arm{ArmParams{}};
  const Arm& model() const { return arm; }
  static Vec2 vec(double a, double b) { return Vec2(a, b); }
};
template <>
struct TwoLink<ArmDynamics> {
  TwoLinkDynamics arm{ArmParams{}};
  const ArmDynamics& model() const { return arm; }
  static VecX vec(double a, double b) { return Vec2(a, b); }
};


}  // namespace

TEMPLATE_TEST_CASE("forward-model score: RMS errors by hand, the off-diagonal counted twice", "[sim][columns]", Arm,
                   ArmDynamics) {
  const TwoLink<TestType> two;
  const auto q = two.vec(0.4, -1.1), dq = two.vec(0.2, -0.3);
  // Closed form at q2 = −1.1 (Table 4.2: p1 = 1.2, p2 = p3 = 0.6).
  const double c2 = std::cos(-1.1);
  const double det = 1.2 * 0.6 - 0.36 * c2 * c2;
  const Eigen::Vector3d minv(0.6 / det, -(0.6 + 0.6 * c2) / det, (1.8 + 1.2 * c2) / det);
  ForwardModelViewT<TestType> view(2);
  view.cmac_minv = minv + Eigen::Vector3d(0.0, 0.5, 0.0);   // ‖·‖_F = √(2·0.25)
  view.model_minv = minv + Eigen::Vector3d(0.3, 0.0, 0.4);  // ‖·‖_F = 0.5
  ForwardModelScoreT<TestType> score(view);
  score.start_lap();
  score.sample(two.model(), q, dq);
  const Arm closed(ArmParams{});
  const Vec2 f = -(closed.inverse_mass_matrix(Vec2(0.4, -1.1)) * closed.bias_vector(Vec2(0.4, -1.1), Vec2(0.2, -0.3)));
  view.cmac_f = f + Vec2(3.0, 4.0);  // after the first sample: a second one with error 5
  score.sample(two.model(), q, dq);
  const std::vector<double> row = lap_row(score);
  REQUIRE(row.size() == 3);
  CHECK_THAT(row[0], WithinRel(std::sqrt(0.5), 1e-12));
  CHECK_THAT(row[1], WithinRel(std::sqrt((std::pow(f.norm(), 2) + 25.0) / 2.0), 1e-12));
  CHECK_THAT(row[2], WithinRel(0.5, 1e-12));
}

TEST_CASE("forward-model score: on three joints the score is zero at the truth and by hand off it", "[sim][columns]") {
  // M = [[2, 1, 0], [1, 2, 0], [0, 0, 4]]: M⁻¹ = [[2/3, −1/3, 0], [−1/3, 2/3, 0], [0, 0, 1/4]];
  // V + G = (1, 2, 8): −M⁻¹(V + G) = −(0, 1, 2).
  MatX m(3, 3);
  m << 2, 1, 0, 1, 2, 0, 0, 0, 4;
  VecX bias(3);
  bias << 1, 2, 8;
  const ConstantArm arm(std::move(m), std::move(bias));
  ForwardModelViewT<ArmDynamics> view(3);
  REQUIRE(view.cmac_minv.size() == 6);
  // Upper triangle row by row: (1,1) (1,2) (1,3) (2,2) (2,3) (3,3).
  view.cmac_minv << 2.0 / 3, -1.0 / 3, 0.0, 2.0 / 3, 0.0, 0.25;
  view.model_minv = view.cmac_minv;
  view.cmac_f << 0.0, -1.0, -2.0;
  view.model_f = view.cmac_f;
  ForwardModelScoreT<ArmDynamics> score(view);
  const VecX q = VecX::Zero(3), dq = VecX::Zero(3);
  score.start_lap();
  score.sample(arm, q, dq);
  std::vector<double> row = lap_row(score);
  REQUIRE(row.size() == 3);
  for (double v : row) CHECK_THAT(v, WithinAbs(0.0, 1e-15));

  // Off the truth: (1,3) by 0.5 (counted twice: √(2·0.25)), C_F's third entry by 2.
  view.cmac_minv(2) += 0.5;
  view.cmac_f(2) += 2.0;
  score.start_lap();
  score.sample(arm, q, dq);
  row = lap_row(score);
  CHECK_THAT(row[0], WithinRel(std::sqrt(0.5), 1e-12));
  CHECK_THAT(row[1], WithinRel(2.0, 1e-12));
  CHECK_THAT(row[2], WithinAbs(0.0, 1e-15));

  const Table trace = trace_row(score);
  const std::vector<std::string> names{
      "cmac_minv_11_per_kg_m2", "cmac_minv_12_per_kg_m2", "cmac_minv_13_per_kg_m2", "cmac_minv_22_per_kg_m2",
      "cmac_minv_23_per_kg_m2", "cmac_minv_33_per_kg_m2", "true_minv_11_per_kg_m2", "true_minv_12_per_kg_m2",
      "true_minv_13_per_kg_m2", "true_minv_22_per_kg_m2", "true_minv_23_per_kg_m2", "true_minv_33_per_kg_m2",
      "model_minv_11_per_kg_m2", "model_minv_12_per_kg_m2", "model_minv_13_per_kg_m2", "model_minv_22_per_kg_m2",
      "model_minv_23_per_kg_m2", "model_minv_33_per_kg_m2", "cmac_f_1_rad_s2", "cmac_f_2_rad_s2", "cmac_f_3_rad_s2",
      "true_f_1_rad_s2", "true_f_2_rad_s2", "true_f_3_rad_s2", "model_f_1_rad_s2", "model_f_2_rad_s2", "model_f_3_rad_s2"};
  CHECK(trace.columns == names);
  REQUIRE(trace.values.size() == names.size());
  CHECK_THAT(trace.values[7], WithinAbs(-1.0 / 3, 1e-15));  // true (1,2)
  CHECK_THAT(trace.values[11], WithinAbs(0.25, 1e-15));     // true (3,3)
  CHECK_THAT(trace.values[23], WithinAbs(-2.0, 1e-15));     // true f_3
}

TEST_CASE("forward-model score: the controller's g serves as the truth only for the same arm at the same state",
          "[sim][columns]") {
  // The score takes the view's model estimate when the plant's arm has the controller's model's
  // coefficients and the true state is the measured one; the truth must then be the closed
  // form's, bit for bit, and any other arm or state must be evaluated on its own.
  const Arm arm(ArmParams{});
  ForwardCmacParams p;
  p.cmac_m = p.cmac_f = default_network_params(2);
  ForwardCmac c(arm, p);
  ControlInput in;
  in.q = Vec2(0.7, -1.3);
  in.dq = Vec2(0.25, -0.4);
  in.ref.q = Vec2(0.69, -1.28);
  in.ref.dq = Vec2(0.2, -0.35);
  in.ref.ddq = Vec2(0.1, 0.05);
  c.compute(in);
  const ForwardModelView& view = c.forward_model();
  REQUIRE(view.model != nullptr);
  ForwardModelScore score(view);

  // The truth of `truth_arm` at q, dq by the closed form, as the test computes it.
  const auto expect_truth = [&](const Arm& truth_arm, const Vec2& q, const Vec2& dq) {
    score.start_lap();
    score.sample(truth_arm, q, dq);
    const Table t = trace_row(score);
    const Mat2 minv = truth_arm.inverse_mass_matrix(q);
    const Vec2 f = -(minv * truth_arm.bias_vector(q, dq));
    // Columns: cmac_minv 0–2, true_minv 3–5, model_minv 6–8, cmac_f 9–10, true_f 11–12.
    CHECK(t.values[3] == minv(0, 0));
    CHECK(t.values[4] == minv(0, 1));
    CHECK(t.values[5] == minv(1, 1));
    CHECK(t.values[11] == f(0));
    CHECK(t.values[12] == f(1));
    return lap_row(score);
  };
  // Same arm, same state: g is the truth, so the model estimate's error is exactly 0.
  const std::vector<double> same = expect_truth(arm, in.q, in.dq);
  CHECK(same[2] == 0.0);
  // Another arm (a heavier link 2), another q, another q̇: the score's own truth, g's error > 0.
  ArmParams heavy;
  heavy.m2 = 0.7;
  CHECK(expect_truth(Arm(heavy), in.q, in.dq)[2] > 0.0);
  CHECK(expect_truth(arm, Vec2(0.7, -1.3 + 1e-9), in.dq)[2] > 0.0);
  CHECK(expect_truth(arm, in.q, Vec2(0.25, -0.4 + 1e-9))[2] == 0.0);  // M⁻¹ depends on q only
}
