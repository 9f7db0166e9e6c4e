#include "fdcmac/sim/simulator.hpp"

#include <cmath>
#include <cstring>
#include <limits>

#include <catch2/catch.hpp>

#include "fdcmac/control/computed_torque.hpp"
#include "fdcmac/sim/lap_reference.hpp"
#include "fdcmac/task/square_task.hpp"
#include "arm_table_4_2.hpp"

using namespace fdcmac;

namespace {

// Returns a fixed torque and counts its calls.
class ConstantTorque final : public Controller {
 public:
  explicit ConstantTorque(Vec2 tau) : tau_(std::move(tau)) {}
  Vec2 compute(const ControlInput& in) override {
    ++calls;
    last_t = in.t;
    return tau_;
  }
  void trace_columns(ColumnSink& out) const override { out.put("calls", "count", "compute() calls so far", calls); }
  void lap_columns(ColumnSink& out) const override {
    out.put("calls_in_lap", "count", "compute() calls in the lap", calls - calls_at_lap_start);
  }
  void start_lap() override { calls_at_lap_start = calls; }
  int calls = 0;
  int calls_at_lap_start = 0;
  double last_t = -1.0;

 private:
  Vec2 tau_;
};

class FaultyController final : public Controller {
 public:
  Vec2 compute(const ControlInput& in) override {
    faulty_ = in.t >= 1.0;
    return Vec2::Zero();
  }
  std::optional<std::string> fault() const override {
    return faulty_ ? std::optional<std::string>("weights left the table") : std::nullopt;
  }

 private:
  bool faulty_ = false;
};

SimulationOptions short_options(int laps) {
  SimulationOptions o;
  o.iterations = laps;
  o.recorder.trace_iterations = {1};
  return o;
}

using test::kArm;
const SquareTaskParams kTask{};

}  // namespace

TEST_CASE("simulator: zero-order hold calls the controller once per control period", "[sim]") {
  const Arm arm(kArm);
  const SquareTask task(kTask, kArm);
  ConstantTorque c(Vec2::Zero());
  SimulationOptions o = short_options(2);
  o.control_every = 5;
  // Zero torque at rest: V(q, 0) = 0, so the arm stays put; this test is about sampling.
  const SimulationResult r = simulate(arm, task, c, o);
  REQUIRE_FALSE(r.status.diverged);
  CHECK(r.plant_steps == 24000);
  CHECK(r.control_steps == 24000 / 5);
  CHECK(c.calls == 4800);
  CHECK_THAT(c.last_t, Catch::Matchers::WithinAbs(23.995, 1e-12));
  const Table& it = r.iterations;
  REQUIRE(it.rows() == 2);
  CHECK(it.at(0, it.column("calls_in_lap")) == 2400);
  CHECK(it.at(1, it.column("samples")) == 12000);
  // Trace: lap 1 only, every 10th step, with the controller's signal as a column.
  CHECK(r.trace.rows() == 1200);
  CHECK(r.trace.column("calls") < r.trace.columns.size());
}

TEST_CASE("simulator: divergence is a recorded status, not a crash", "[sim]") {
  const Arm arm(kArm);
  const SquareTask task(kTask, kArm);

  SECTION("torque beyond the bound") {
    ConstantTorque c(Vec2(2e4, 0.0));
    const SimulationResult r = simulate(arm, task, c, short_options(3));
    CHECK(r.status.diverged);
    CHECK(r.status.iteration == 1);
    CHECK(r.status.t == 0.0);
    CHECK_THAT(r.status.reason, Catch::Matchers::Contains("exceeds sim.max_torque"));
    CHECK(r.iterations.rows() == 1);
  }
  SECTION("speed beyond the bound") {
    ConstantTorque c(Vec2(50.0, -50.0));  // accelerates until |q̇| passes 50 rad/s
    const SimulationResult r = simulate(arm, task, c, short_options(3));
    CHECK(r.status.diverged);
    CHECK_THAT(r.status.reason, Catch::Matchers::Contains("exceeds sim.max_joint_speed"));
    CHECK(r.status.t > 0.0);
    const Table& it = r.iterations;
    REQUIRE(it.rows() == static_cast<std::size_t>(r.status.iteration));
    CHECK(it.at(it.rows() - 1, it.column("samples")) < 12000);  // the partial lap is kept and marked
  }
  SECTION("non-finite torque") {
    ConstantTorque c(Vec2(std::numeric_limits<double>::quiet_NaN(), 0.0));
    const SimulationResult r = simulate(arm, task, c, short_options(1));
    CHECK(r.status.diverged);
    CHECK(r.status.reason == "non-finite torque");
  }
  SECTION("controller fault") {
    FaultyController c;
    const SimulationResult r = simulate(arm, task, c, short_options(1));
    CHECK(r.status.diverged);
    CHECK(r.status.reason == "weights left the table");
    CHECK_THAT(r.status.t, Catch::Matchers::WithinAbs(1.0, 1e-12));
  }
}

TEST_CASE("simulator: the same inputs give bit-identical tables", "[sim]") {
  const Arm arm(ArmParams{0.6, 1.4, 1.0, 1.0});
  const SquareTask task(kTask, kArm);
  auto once = [&] {
    ComputedTorque c(Arm(kArm), ComputedTorqueParams{0.5, true});
    return simulate(arm, task, c, short_options(2));
  };
  const SimulationResult a = once();
  const SimulationResult b = once();
  REQUIRE(a.iterations.values.size() == b.iterations.values.size());
  REQUIRE(a.trace.values.size() == b.trace.values.size());
  CHECK(std::memcmp(a.iterations.values.data(), b.iterations.values.data(), a.iterations.values.size() * sizeof(double)) == 0);
  CHECK(std::memcmp(a.trace.values.data(), b.trace.values.data(), a.trace.values.size() * sizeof(double)) == 0);
}

TEST_CASE("simulator: invalid options throw", "[sim]") {
  const Arm arm(kArm);
  const SquareTask task(kTask, kArm);
  ConstantTorque c(Vec2::Zero());
  SimulationOptions o = short_options(1);
  o.dt = 0.007;  // 12 s is not a whole number of 7 ms steps
  CHECK_THROWS_AS(simulate(arm, task, c, o), std::invalid_argument);
  o = short_options(0);
  CHECK_THROWS_AS(simulate(arm, task, c, o), std::invalid_argument);
  o = short_options(1);
  o.control_every = 0;
  CHECK_THROWS_AS(simulate(arm, task, c, o), std::invalid_argument);
}

TEST_CASE("simulator: lap RMS metrics match a direct computation from the trace", "[sim]") {
  // Trace every step of lap 1 and recompute rms |τ| and max position error from it.
  const Arm arm(ArmParams{0.6, 1.6, 1.0, 1.0});
  const SquareTask task(kTask, kArm);
  ComputedTorque c(Arm(kArm), ComputedTorqueParams{0.5, true});
  SimulationOptions o = short_options(1);
  o.recorder.trace_stride = 1;
  const SimulationResult r = simulate(arm, task, c, o);
  const Table& tr = r.trace;
  REQUIRE(tr.rows() == 12000);
  double sum_tau1 = 0.0, max_pos = 0.0, sum_e2 = 0.0;
  for (std::size_t i = 0; i < tr.rows(); ++i) {
    sum_tau1 += std::pow(tr.at(i, tr.column("tau_1_Nm")), 2);
    sum_e2 += std::pow(tr.at(i, tr.column("q_2_rad")) - tr.at(i, tr.column("q_des_2_rad")), 2);
    const double ex = tr.at(i, tr.column("x_m")) - tr.at(i, tr.column("x_des_m"));
    const double ey = tr.at(i, tr.column("y_m")) - tr.at(i, tr.column("y_des_m"));
    max_pos = std::max(max_pos, std::hypot(ex, ey));
  }
  const Table& it = r.iterations;
  CHECK_THAT(it.at(0, it.column("rms_tau_1_Nm")), Catch::Matchers::WithinRel(std::sqrt(sum_tau1 / 12000.0), 1e-12));
  CHECK_THAT(it.at(0, it.column("rms_q_err_2_rad")), Catch::Matchers::WithinRel(std::sqrt(sum_e2 / 12000.0), 1e-9));
  CHECK_THAT(it.at(0, it.column("max_pos_err_m")), Catch::Matchers::WithinRel(max_pos, 1e-9));
}

TEST_CASE("simulator: the torque measures of C5 match a direct computation from the trace", "[sim]") {
  // Two laps, every step traced: RMS of ‖τ‖ over each lap's first second (1000 steps at 1 ms),
  // peak ‖τ‖ per lap, and RMS of ‖τ‖ over all laps so far. The model's wrong masses make the
  // two laps differ.
  const Arm arm(ArmParams{0.6, 1.6, 1.0, 1.0});
  const SquareTask task(kTask, kArm);
  ComputedTorque c(Arm(kArm), ComputedTorqueParams{0.5, true});
  SimulationOptions o = short_options(2);
  o.recorder.trace_iterations = {1, 2};
  o.recorder.trace_stride = 1;
  const SimulationResult r = simulate(arm, task, c, o);
  const Table& tr = r.trace;
  REQUIRE(tr.rows() == 24000);
  const Table& it = r.iterations;
  double sum_all = 0.0;
  for (int lap = 0; lap < 2; ++lap) {
    double sum_first = 0.0, peak = 0.0;
    for (std::size_t k = 0; k < 12000; ++k) {
      const std::size_t i = static_cast<std::size_t>(lap) * 12000 + k;
      const double sq = std::pow(tr.at(i, tr.column("tau_1_Nm")), 2) + std::pow(tr.at(i, tr.column("tau_2_Nm")), 2);
      if (k < 1000) sum_first += sq;
      peak = std::max(peak, std::sqrt(sq));
      sum_all += sq;
    }
    const auto lap_row = static_cast<std::size_t>(lap);
    CAPTURE(lap);
    CHECK_THAT(it.at(lap_row, it.column("rms_tau_norm_first_second_Nm")), Catch::Matchers::WithinRel(std::sqrt(sum_first / 1000.0), 1e-12));
    CHECK_THAT(it.at(lap_row, it.column("max_tau_norm_Nm")), Catch::Matchers::WithinRel(peak, 1e-12));
    CHECK_THAT(it.at(lap_row, it.column("rms_tau_norm_all_laps_Nm")), Catch::Matchers::WithinRel(std::sqrt(sum_all / (12000.0 * (lap + 1))), 1e-12));
  }
  // Lap 2's first second differs from lap 1's (the transient of the start is gone).
  CHECK(it.at(0, it.column("rms_tau_norm_first_second_Nm")) != it.at(1, it.column("rms_tau_norm_first_second_Nm")));
}

TEST_CASE("simulator: memory is reserved for the traced rows only, not per plant step", "[sim][memory]") {
  const Arm arm(kArm);
  const SquareTask task(kTask, kArm);
  ConstantTorque c(Vec2::Zero());
  SimulationOptions o = short_options(3);
  o.recorder.trace_iterations = {2, 3, 2, 7};  // lap 2 twice, lap 7 beyond the run: 2 traced laps
  o.recorder.trace_stride = 7;                 // 12000 steps: ⌈12000 / 7⌉ = 1715 rows per lap
  const SimulationResult r = simulate(arm, task, c, o);
  REQUIRE_FALSE(r.status.diverged);
  const std::size_t rows = 2 * ((12000 + 6) / 7);
  CHECK(r.trace.rows() == rows);
  CHECK(r.trace.values.capacity() == rows * r.trace.columns.size());  // exactly, no growth slack
  CHECK(r.iterations.values.capacity() == 3 * r.iterations.columns.size());
  RecorderOptions ro;
  ro.trace_iterations = {1, 1, 4};
  ro.trace_stride = 10;
  ro.lap_steps = 12000000;  // dt = 1 µs
  ro.iterations = 3;
  CHECK(traced_rows(ro) == 1200000);
}

TEST_CASE("lap reference: tabulated up to its limit, evaluated beyond it, the same values either way", "[sim][memory]") {
  const SquareTask task(kTask, kArm);
  LapReference table = lap_reference(task, 1e-3, 12000);
  const double dt_fine = 12.0 / static_cast<double>(LapReference::kMaxTabulatedSteps + 1);
  LapReference evaluated = lap_reference(task, dt_fine, LapReference::kMaxTabulatedSteps + 1);
  CHECK(table.tabulated());
  CHECK_FALSE(evaluated.tabulated());
  for (std::int64_t k : {std::int64_t{0}, std::int64_t{1}, std::int64_t{4321}, std::int64_t{11999}}) {
    const JointReference j = task.joint(static_cast<double>(k) * 1e-3);
    CHECK(table.joint(k).q == j.q);
    CHECK(table.joint(k).ddq == j.ddq);
    CHECK(table.tool(k) == task.cartesian(static_cast<double>(k) * 1e-3).p);
    const double t = static_cast<double>(k) * dt_fine;
    CHECK(evaluated.joint(k).dq == task.joint(t).dq);
    CHECK(evaluated.tool(k) == task.cartesian(t).p);
  }
}
