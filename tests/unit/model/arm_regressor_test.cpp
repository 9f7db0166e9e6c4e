// Tests for lib/fdcmac/model/arm_regressor.hpp: Y(q, q̇, v, a) θ = M(q) a + F(q, q̇) v (+ G(q)),
// checked against the Arm's own matrices and against the independent reference values.
#include "fdcmac/model/arm_regressor.hpp"

#include <random>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "reference_data.hpp"

using namespace fdcmac;
using fdcmac::test::check_close;

namespace {


struct RandomArguments {
  std::mt19937_64 rng{20240607};
  double uniform(double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
  Vec2 vec(double lo, double hi) { return Vec2(uniform(lo, hi), uniform(lo, hi)); }
};

}  // namespace

TEST_CASE("arm regressor: Y theta = M a + F v (+ G) for random arms and arguments", "[baseline][arm_regressor]") {
  RandomArguments r;
  for (const bool gravity : {false, true}) {
    for (int n = 0; n < 250; ++n) {
      ArmParams p{r.uniform(0.1, 3.0), r.uniform(0.1, 3.0), r.uniform(0.3, 2.0), r.uniform(0.3, 2.0),
                  gravity ? r.uniform(1.0, 12.0) : 0.0};
      const Arm arm(p);
      const Vec2 q = r.vec(-2.0 * kPi, 2.0 * kPi), dq = r.vec(-5.0, 5.0);
      const Vec2 v = r.vec(-5.0, 5.0), a = r.vec(-20.0, 20.0);
      CAPTURE(gravity, n);
      const ArmParameters theta = arm_parameters(arm);
      REQUIRE(theta.size() == (gravity ? 5 : 3));
      const ArmRegressor Y = arm_regressor(q, dq, v, a, gravity);
      REQUIRE(Y.cols() == theta.size());
      // Independent evaluation from the Arm's own M, F and G (arm.hpp).
      const Vec2 expected = arm.mass_matrix(q) * a + arm.coriolis_matrix(q, dq) * v + arm.gravity_vector(q);
      check_close(Vec2(Y * theta), expected, 1e-12, 1e-11);  // terms up to ~1e3 N·m
      // v = q̇, a = q̈: the inverse dynamics.
      check_close(Vec2(arm_regressor(q, dq, dq, a, gravity) * theta), arm.inverse_dynamics(q, dq, a), 1e-12, 1e-11);
      // The matrices of θ are the Arm's.
      check_close(mass_matrix_of(theta, q), arm.mass_matrix(q), 1e-14, 1e-14);
      check_close(coriolis_matrix_of(theta, q, dq), arm.coriolis_matrix(q, dq), 1e-14, 1e-14);
      check_close(gravity_vector_of(theta, q), arm.gravity_vector(q), 1e-14, 1e-14);
    }
  }
}

TEST_CASE("arm regressor: gravity columns are [c1, c12] and [0, c12]", "[baseline][arm_regressor]") {
  const Vec2 q(0.3, -1.1);
  const ArmRegressor Y = arm_regressor(q, Vec2(0.4, -0.2), Vec2(1.0, 2.0), Vec2(-0.5, 0.7), true);
  CHECK(Y(0, 3) == std::cos(0.3));
  CHECK(Y(1, 3) == 0.0);
  CHECK(Y(0, 4) == std::cos(0.3 - 1.1));
  CHECK(Y(1, 4) == std::cos(0.3 - 1.1));
  // The inertial columns do not depend on whether gravity is on.
  const ArmRegressor Y3 = arm_regressor(q, Vec2(0.4, -0.2), Vec2(1.0, 2.0), Vec2(-0.5, 0.7), false);
  REQUIRE(Y3.cols() == 3);
  CHECK(Y.leftCols(3) == Y3);
}

TEST_CASE("arm regressor: Y theta = M a + F v with the reference M and F of reference_values.json", "[baseline][arm_regressor]") {
  const Json& entries = test::reference_values()["dynamics"];
  REQUIRE(entries.size() >= 6);
  RandomArguments r;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Json& e = entries[i];
    ArmParams p;
    p.m1 = e["m1"].get<double>();
    p.m2 = e["m2"].get<double>();
    const ArmParameters theta = arm_parameters(Arm(p));
    const Vec2 q = test::to_vec2(e["q"]), dq = test::to_vec2(e["qdot"]);
    const Mat2 M = test::to_mat2(e["M"]), F = test::to_mat2(e["F"]);
    for (int n = 0; n < 40; ++n) {
      const Vec2 v = r.vec(-3.0, 3.0), a = r.vec(-10.0, 10.0);
      CAPTURE(i, n);
      check_close(Vec2(arm_regressor(q, dq, v, a, false) * theta), Vec2(M * a + F * v), 1e-12, 1e-12);
    }
    // v = q̇, a = 0: the reference V = F q̇.
    check_close(Vec2(arm_regressor(q, dq, dq, Vec2::Zero(), false) * theta), test::to_vec2(e["F_qdot"]), 1e-12, 1e-15);
  }
}

TEST_CASE("arm regressor: parameters and their column names", "[baseline][arm_regressor]") {
  const Arm flat(ArmParams{0.7, 1.9, 1.3, 0.8});
  const ArmParameters t3 = arm_parameters(flat);
  REQUIRE(t3.size() == 3);
  CHECK(t3(0) == flat.p1());
  CHECK(t3(1) == flat.p2());
  CHECK(t3(2) == flat.p3());
  const Arm vertical(ArmParams{0.7, 1.9, 1.3, 0.8, 9.81});
  const ArmParameters t5 = arm_parameters(vertical);
  REQUIRE(t5.size() == 5);
  CHECK(t5(3) == (0.7 + 1.9) * 1.3 * 9.81);
  CHECK(t5(4) == 1.9 * 0.8 * 9.81);
  std::vector<std::string> names, units;
  const ClosedFormRegressor y(vertical);
  for (const EstimateColumn& c : y.estimate_columns()) {
    names.push_back(c.name);
    units.push_back(c.unit);
  }
  CHECK(names == std::vector<std::string>{"p1_hat_kg_m2", "p2_hat_kg_m2", "p3_hat_kg_m2", "p4_hat_N_m", "p5_hat_N_m"});
  CHECK(units == std::vector<std::string>{"kg·m²", "kg·m²", "kg·m²", "N·m", "N·m"});
  CHECK(ClosedFormRegressor(flat).estimate_columns().size() == 3);
  // A chain's names (model/arm_regressor_chain.hpp) by the same rule.
  CHECK(estimate_column("seg_mcx_kg_m").name == "seg_mcx_hat_kg_m");
  CHECK(estimate_column("seg_mcx_kg_m").unit == "kg·m");
  CHECK(estimate_column("seg_m_kg").name == "seg_m_hat_kg");
  CHECK(estimate_column("seg_izz_kg_m2").unit == "kg·m²");
  CHECK_THROWS_AS(estimate_column("p1"), std::logic_error);
}
