#include "fdcmac/control/computed_torque.hpp"

#include <catch2/catch.hpp>

#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/control/computed_torque_config.hpp"
#include "reference_data.hpp"
#include "two_link_models.hpp"

using namespace fdcmac;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEMPLATE_TEST_CASE("computed torque: law of eq. 2.2.0.10 at a fixed state, against reference M and V", "[computed_torque]",
                   Arm, ArmDynamics) {
  // reference_values.json dynamics[2]: q = (1, -1), q̇ = (0.5, -0.3), m1 = m2 = 0.6. On both model
  // types: the closed form, and two_link.urdf through ArmDynamics (its M, V by Newton–Euler).
  using Model = test::TwoLinkModel<TestType>;
  const Json entry = test::reference_values()["dynamics"][2];
  const Vec2 q = test::to_vec2(entry["q"]);
  const Vec2 dq = test::to_vec2(entry["qdot"]);
  const Mat2 M = test::to_mat2(entry["M"]);
  const Vec2 V = test::to_vec2(entry["F_qdot"]);
  // e1 = (0.01, -0.02), e2 = (0.03, 0.04)
  const ControlInputT<TestType> in =
      test::two_link_input<TestType>(q, dq, q - Vec2(0.01, -0.02), dq - Vec2(0.03, 0.04), Vec2(0.2, -0.1));
  const double k = 2.0;
  const Vec2 e1(0.01, -0.02), e2(0.03, 0.04);

  ComputedTorqueT<TestType> ct(Model::make(), ComputedTorqueParams{k, true});
  const Vec2 expected = M * (Vec2(0.2, -0.1) - k * e2 - k * e1) + V;
  const ArmVec<TestType> tau = ct.compute(in);
  CHECK_THAT(tau(0), WithinRel(expected(0), 1e-12));
  CHECK_THAT(tau(1), WithinRel(expected(1), 1e-12));

  ComputedTorqueT<TestType> no_ff(Model::make(), ComputedTorqueParams{k, false});
  const Vec2 expected_no_ff = M * (-k * e2 - k * e1) + V;
  const ArmVec<TestType> tau_no_ff = no_ff.compute(in);
  CHECK_THAT(tau_no_ff(0), WithinRel(expected_no_ff(0), 1e-12));
  CHECK_THAT(tau_no_ff(1), WithinRel(expected_no_ff(1), 1e-12));

  // Per-joint gains: Kp = diag(3, 1), Kv = diag(2, 4).
  ComputedTorqueT<TestType> diag(Model::make(),
                                 ComputedTorqueParamsT<TestType>{Model::vec(Vec2(3.0, 1.0)), Model::vec(Vec2(2.0, 4.0)), true});
  const Vec2 expected_diag = M * (Vec2(0.2, -0.1) - Vec2(2.0 * 0.03, 4.0 * 0.04) - Vec2(3.0 * 0.01, 1.0 * -0.02)) + V;
  const ArmVec<TestType> tau_diag = diag.compute(in);
  CHECK_THAT(tau_diag(0), WithinRel(expected_diag(0), 1e-12));
  CHECK_THAT(tau_diag(1), WithinRel(expected_diag(1), 1e-12));

  CHECK_THROWS_AS(ComputedTorqueT<TestType>(Model::make(), ComputedTorqueParams{0.0, true}), std::invalid_argument);
  CHECK_THROWS_WITH(
      ComputedTorqueT<TestType>(Model::make(), ComputedTorqueParamsT<TestType>{Model::vec(Vec2(1.0, -1.0)), Model::vec(Vec2(1.0, 1.0)), true}),
      Catch::Matchers::Contains("kp of joint 2 must be finite and > 0"));
}

namespace {

ExperimentResult run_ct(double gain, const std::string& model, double payload, int laps, double dt = 1e-3) {
  ExperimentConfig c;
  c.sim.dt = dt;
  c.sim.control_period = dt;
  c.iterations = laps;
  c.payload = payload;
  c.controller.get<ComputedTorqueConfig>().gain = gain;
  c.controller.get<ComputedTorqueConfig>().model = model == "real" ? ModelChoice::real : ModelChoice::nominal;
  c.output.trace_iterations = {1};
  return run_experiment(c);
}

double column_max(const Table& t, const std::string& name) {
  double m = 0.0;
  const std::size_t c = t.column(name);
  REQUIRE(c < t.columns.size());
  for (std::size_t r = 0; r < t.rows(); ++r) m = std::max(m, t.at(r, c));
  return m;
}

}  // namespace

TEST_CASE("computed torque: the exact model with Tc = dt tracks the square almost exactly", "[computed_torque][sim]") {
  // With the exact model the closed loop is ë = −k ė − k e, driven only by the zero-order
  // hold of τ over each step, so the error is first order in dt. Measured over 2 laps at
  // dt = 1 ms: max position error 2.82e-6 m (k = 0.5) and 4.8e-7 m (k = 5); rms e1 below
  // 1.8e-6 rad. Bounds are about 10× that.
  for (double gain : {0.5, 5.0}) {
    CAPTURE(gain);
    const ExperimentResult r = run_ct(gain, "real", 0.0, 2, 1e-3);
    REQUIRE_FALSE(r.simulation.status.diverged);
    const Table& it = r.simulation.iterations;
    CHECK(column_max(it, "max_pos_err_m") < 3e-5);
    CHECK(column_max(it, "rms_q_err_1_rad") < 2e-5);
    CHECK(column_max(it, "rms_q_err_2_rad") < 2e-5);
  }
  // First order in dt: halving the step halves the error (measured ratio 2.000).
  const double e_1ms = column_max(run_ct(0.5, "real", 0.0, 2, 1e-3).simulation.iterations, "max_pos_err_m");
  const double e_half = column_max(run_ct(0.5, "real", 0.0, 2, 5e-4).simulation.iterations, "max_pos_err_m");
  CHECK_THAT(e_1ms / e_half, WithinAbs(2.0, 0.1));
}

TEST_CASE("computed torque: with a payload and the nominal model the error grows with payload", "[computed_torque][sim]") {
  double previous = -1.0;
  for (double payload : {0.0, 0.5, 1.0, 2.0}) {
    CAPTURE(payload);
    const ExperimentResult r = run_ct(0.5, "nominal", payload, 2);
    REQUIRE_FALSE(r.simulation.status.diverged);
    const double err = r.simulation.iterations.at(1, r.simulation.iterations.column("max_pos_err_m"));
    if (payload == 0.0) {
      CHECK(err < 3e-5);  // nominal == real without payload: the ZOH error above
    } else {
      CHECK(err > 1e-3);  // clearly non-zero: a mass error of 0.5 kg or more at gain 0.5
      CHECK(err > previous);
    }
    previous = err;
  }
}
