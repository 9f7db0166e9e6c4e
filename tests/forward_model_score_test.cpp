#include "fdcmac/sim/forward_model_score.hpp"

#include <cmath>

#include <catch2/catch.hpp>

#include "fdcmac/io/column_sink.hpp"

using namespace fdcmac;

namespace {

// The lap row of `score` after its declaration pass.
std::vector<double> lap_row(const ForwardModelScore& score) {
  Table t;
  ColumnSink sink(t);
  sink.begin_declaration();
  score.lap_columns(sink);
  sink.end_row();
  score.lap_columns(sink);
  sink.end_row();
  return t.values;
}

}  // namespace

TEST_CASE("forward-model score: RMS errors by hand, the off-diagonal counted twice", "[sim][columns]") {
  const Arm arm(ArmParams{});
  const Vec2 q(0.4, -1.1), dq(0.2, -0.3);
  // Closed form at q2 = −1.1 (Table 4.2: p1 = 1.2, p2 = p3 = 0.6).
  const double c2 = std::cos(-1.1);
  const double det = 1.2 * 0.6 - 0.36 * c2 * c2;
  const Eigen::Vector3d minv(0.6 / det, -(0.6 + 0.6 * c2) / det, (1.8 + 1.2 * c2) / det);
  ForwardModelView view;
  view.cmac_minv = minv + Eigen::Vector3d(0.0, 0.5, 0.0);   // ‖·‖_F = √(2·0.25)
  view.model_minv = minv + Eigen::Vector3d(0.3, 0.0, 0.4);  // ‖·‖_F = 0.5
  ForwardModelScore score(view);
  score.start_lap();
  score.sample(arm, q, dq);
  const Vec2 f = -(arm.inverse_mass_matrix(q) * arm.bias_vector(q, dq));
  view.cmac_f = f + Vec2(3.0, 4.0);  // after the first sample: a second one with error 5
  score.sample(arm, q, dq);
  const std::vector<double> row = lap_row(score);
  REQUIRE(row.size() == 3);
  CHECK_THAT(row[0], Catch::Matchers::WithinRel(std::sqrt(0.5), 1e-12));
  CHECK_THAT(row[1], Catch::Matchers::WithinRel(std::sqrt((std::pow(f.norm(), 2) + 25.0) / 2.0), 1e-12));
  CHECK_THAT(row[2], Catch::Matchers::WithinRel(0.5, 1e-12));
}
