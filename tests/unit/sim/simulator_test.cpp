#include "fdcmac/sim/simulator.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include <catch2/catch.hpp>

#include "arm_table_4_2.hpp"
#include "robot_files.hpp"

#include "fdcmac/control/computed_torque.hpp"
#include "fdcmac/control/forward_cmac.hpp"
#include "fdcmac/control/pd_controller.hpp"
#include "fdcmac/model/two_link_dynamics.hpp"
#include "fdcmac/model/urdf_arm.hpp"
#include "fdcmac/sim/lap_reference.hpp"
#include "fdcmac/task/joint_task.hpp"
#include "fdcmac/task/square_task.hpp"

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

// Faults from t = 1 s on: the flag the simulator checks, and (`message`) the reason.
class FaultyController final : public Controller {
 public:
  explicit FaultyController(bool message = true) : message_(message) {}
  Vec2 compute(const ControlInput& in) override {
    if (in.t >= 1.0 && message_) set_fault("weights left the table");
    faulted_ = in.t >= 1.0;
    return Vec2::Zero();
  }

 private:
  bool message_;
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
  SECTION("controller fault") {
    FaultyController c;
    const SimulationResult r = simulate(arm, task, c, short_options(1));
    CHECK(r.status.diverged);
    CHECK(r.status.reason == "weights left the table");
    CHECK_THAT(r.status.t, Catch::Matchers::WithinAbs(1.0, 1e-12));
  }
  SECTION("controller fault without a message") {
    FaultyController c(false);
    const SimulationResult r = simulate(arm, task, c, short_options(1));
    CHECK(r.status.diverged);
    CHECK(r.status.reason == "controller fault");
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

// The pipeline on a chain (sim/simulator, sim/recorder, model/plant, control/computed_torque,
// control/pd_controller instantiated on ArmDynamics): computed torque with the exact model tracks to
// micrometres on the three-link and the six-joint arm, PD with gravity compensation regulates
// the UR5, the tables' columns per joint, divergence as a result, the checks.
using Catch::Matchers::Contains;
using fdcmac::ComputedTorqueT;
using fdcmac::ComputedTorqueParamsT;
using fdcmac::ControlInputT;
using fdcmac::ControllerT;
using fdcmac::JointTask;
using fdcmac::MinJerkCycle;
using fdcmac::PdT;
using fdcmac::PdParamsT;
using fdcmac::PlantT;
using fdcmac::SimulationOptions;
using fdcmac::SimulationResult;
using fdcmac::Table;
using fdcmac::UrdfArm;
using fdcmac::VecX;

using fdcmac::test::robot;

namespace {


double column_max(const Table& t, const std::string& name) {
  const auto it = std::find(t.columns.begin(), t.columns.end(), name);
  REQUIRE(it != t.columns.end());
  const std::size_t c = static_cast<std::size_t>(it - t.columns.begin());
  double m = 0.0;
  for (std::size_t r = 0; r < t.rows(); ++r) m = std::max(m, t.at(r, c));
  return m;
}

// Every joint moves between two angles and back in one lap (min-jerk, a dwell at each end).
JointTask swing(const VecX& from, const VecX& to, double lap_time) {
  std::vector<fdcmac::JointSignal> joints;
  for (Eigen::Index i = 0; i < from.size(); ++i) joints.emplace_back(MinJerkCycle{{from(i), to(i)}, 0.2 * lap_time / 2});
  return JointTask(lap_time, std::move(joints));
}

// Computed torque with the plant's own model, kp = ωn², kv = 2ωn (critically damped, ωn = 20 rad/s).
// The zero-order hold is the only error source: τ is held over dt while q̈d moves on, a
// disturbance of about jerk·dt/2 in ë + kv ė + kp e = 0, so e ≈ jerk·dt / (2 kp).
SimulationResult run_ct(const std::string& file, const Eigen::Vector3d& g, const JointTask& task, int laps, double dt) {
  PlantT<ArmDynamics> plant(UrdfArm::from_file(file, g));
  const int n = plant.joints();
  ComputedTorqueT<ArmDynamics> ct(UrdfArm::from_file(file, g), ComputedTorqueParamsT<ArmDynamics>{VecX::Constant(n, 400.0), VecX::Constant(n, 40.0), true});
  SimulationOptions o;
  o.dt = dt;
  o.iterations = laps;
  o.recorder.trace_iterations = {laps};
  return simulate(plant, task, ct, o);
}

}  // namespace

TEST_CASE("computed torque with the exact model tracks the three-link arm to micrometres", "[simulator]") {
  VecX a(3), b(3);
  a << 0.3, -0.8, 0.5;
  b << 1.2, -1.6, 1.1;
  const SimulationResult r = run_ct(robot("three_link_planar.urdf"), {0.0, -9.81, 0.0}, swing(a, b, 4.0), 2, 1e-3);
  REQUIRE_FALSE(r.status.diverged);
  REQUIRE(r.iterations.rows() == 2);
  CHECK(r.plant_steps == 8000);
  CHECK(r.control_steps == 8000);
  // Micrometres (measured 12 µm at 1 ms), and halving dt halves the error: the zero-order hold
  // is all that separates the law from the ideal loop.
  const double coarse = column_max(r.iterations, "max_pos_err_m");
  const SimulationResult half = run_ct(robot("three_link_planar.urdf"), {0.0, -9.81, 0.0}, swing(a, b, 4.0), 2, 0.5e-3);
  const double fine = column_max(half.iterations, "max_pos_err_m");
  CAPTURE(coarse, fine);
  CHECK(coarse < 2e-5);
  CHECK(fine / coarse == Approx(0.5).margin(0.05));
  CHECK(column_max(r.iterations, "rms_q_err_3_rad") < 2e-5);
  CHECK(column_max(r.iterations, "max_tau_1_Nm") > 1.0);  // it did move the arm against gravity
  // The trace: every 10th step of the traced lap, the tool in three axes.
  CHECK(r.trace.rows() == 400);
  for (const char* c : {"q_3_rad", "ddq_des_3_rad_s2", "tau_3_Nm", "z_m", "z_des_m", "pos_err_m"}) {
    CAPTURE(c);
    CHECK(std::find(r.trace.columns.begin(), r.trace.columns.end(), c) != r.trace.columns.end());
  }
}

TEST_CASE("computed torque with the exact model tracks the UR5 to micrometres", "[simulator]") {
  VecX a(6), b(6);
  a << 0.0, -1.2, 1.0, -1.4, -1.57, 0.0;
  b << 0.8, -1.6, 1.6, -0.9, -1.0, 0.6;
  const SimulationResult r = run_ct(robot("ur5.urdf"), {0.0, 0.0, -9.81}, swing(a, b, 4.0), 1, 1e-3);
  REQUIRE_FALSE(r.status.diverged);
  const double coarse = column_max(r.iterations, "max_pos_err_m");  // measured 8 µm
  const SimulationResult half = run_ct(robot("ur5.urdf"), {0.0, 0.0, -9.81}, swing(a, b, 4.0), 1, 0.5e-3);
  const double fine = column_max(half.iterations, "max_pos_err_m");
  CAPTURE(coarse, fine);
  CHECK(coarse < 2e-5);
  CHECK(fine / coarse == Approx(0.5).margin(0.05));
  CHECK(column_max(r.iterations, "rms_q_err_6_rad") < 5e-5);
}

TEST_CASE("computed torque on a two-joint chain reduces to the two-link law on the closed form", "[simulator]") {
  // Against the law written out for two joints with the closed-form arm (model/arm.hpp).
  const fdcmac::ArmParams p{0.6, 0.9, 1.0, 0.8, 9.81};
  const fdcmac::Arm arm(p);
  ComputedTorqueT<ArmDynamics> ct(std::make_unique<fdcmac::TwoLinkDynamics>(p), ComputedTorqueParamsT<ArmDynamics>{VecX::Constant(2, 3.0), VecX::Constant(2, 5.0), true});
  ControlInputT<ArmDynamics> in;
  in.q = fdcmac::Vec2(0.4, -1.0);
  in.dq = fdcmac::Vec2(0.3, 0.2);
  in.ref.q = fdcmac::Vec2(0.5, -1.1);
  in.ref.dq = fdcmac::Vec2(0.1, 0.0);
  in.ref.ddq = fdcmac::Vec2(-0.7, 0.4);
  const fdcmac::Vec2 q = in.q, dq = in.dq;
  const fdcmac::Vec2 a = fdcmac::Vec2(in.ref.ddq) - 5.0 * (dq - fdcmac::Vec2(in.ref.dq)) - 3.0 * (q - fdcmac::Vec2(in.ref.q));
  const fdcmac::Vec2 expected = arm.mass_matrix(q) * a + arm.coriolis_vector(q, dq) + arm.gravity_vector(q);
  const VecX tau = ct.compute(in);
  CHECK(std::abs(tau(0) - expected(0)) <= 1e-12 * std::abs(expected(0)));
  CHECK(std::abs(tau(1) - expected(1)) <= 1e-12 * std::abs(expected(1)));
}

TEST_CASE("pd with gravity compensation holds the UR5 at a pose", "[simulator]") {
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  PlantT<ArmDynamics> plant(UrdfArm::from_file(robot("ur5.urdf"), g));
  VecX q0(6), q1(6);
  q0 << 0.0, -1.2, 1.0, -1.4, -1.57, 0.0;
  q1 << 0.2, -1.0, 0.8, -1.2, -1.4, 0.2;
  // Move and rest for the second half of each half-lap: with the exact Ĝ and Kp, Kv > 0 the
  // error decays to zero at rest (Takegaki–Arimoto).
  const JointTask task = swing(q0, q1, 8.0);
  // Gains per joint from the arm's own inertia at q0, ωn = 10 rad/s: uniform gains would make
  // the light wrist joints (M_ii ≈ 0.002 kg·m²) too stiff for RK4 at 1 ms.
  const VecX m = plant.arm().mass_matrix(q0).diagonal();
  PdT<ArmDynamics> pd(UrdfArm::from_file(robot("ur5.urdf"), g), PdParamsT<ArmDynamics>{100.0 * m, 20.0 * m, true});
  SimulationOptions o;
  o.iterations = 1;
  o.recorder.trace_iterations = {1};
  const SimulationResult r = simulate(plant, task, pd, o);
  REQUIRE_FALSE(r.status.diverged);
  // PD does not cancel V: an error while moving, much less than the move, none left at rest.
  const double moving = column_max(r.iterations, "max_pos_err_m");
  CHECK(moving < 0.05);
  const auto it = std::find(r.trace.columns.begin(), r.trace.columns.end(), "pos_err_m");
  const std::size_t c = static_cast<std::size_t>(it - r.trace.columns.begin());
  CHECK(r.trace.at(r.trace.rows() - 1, c) < 1e-4 * std::max(moving, 1e-3) + 1e-6);
}

namespace {

// Zero torque before t = 0.5 s, NaN from then on, on either arm model.
template <class Model>
struct NanAfterHalfSecond final : fdcmac::ControllerT<Model> {
  fdcmac::ArmVec<Model> compute(const fdcmac::ControlInputT<Model>& in) override {
    using V = fdcmac::ArmVec<Model>;
    return in.t < 0.5 ? V(V::Zero(in.q.size())) : V(V::Constant(in.q.size(), std::numeric_limits<double>::quiet_NaN()));
  }
};

// The closed loop the divergence test runs on each arm model: the two-link arm on the thesis's
// square (12 s laps), the three-link chain without gravity on a 1 s joint swing.
template <class Model>
struct DivergenceLoop;
template <>
struct DivergenceLoop<fdcmac::Arm> {
  static SimulationResult run(fdcmac::Controller& c, const SimulationOptions& o) {
    return simulate(fdcmac::Arm(kArm), fdcmac::SquareTask(kTask, kArm), c, o);
  }
};
template <>
struct DivergenceLoop<fdcmac::ArmDynamics> {
  static SimulationResult run(ControllerT<ArmDynamics>& c, const SimulationOptions& o) {
    PlantT<ArmDynamics> plant(UrdfArm::from_file(robot("three_link_planar.urdf"), Eigen::Vector3d::Zero()));
    return simulate(plant, swing(VecX::Zero(3), VecX::Constant(3, 0.5), 1.0), c, o);
  }
};

}  // namespace

TEMPLATE_TEST_CASE("simulator: a non-finite torque is a recorded divergence, and the partial lap keeps its row",
                   "[sim][simulator]", fdcmac::Arm, fdcmac::ArmDynamics) {
  NanAfterHalfSecond<TestType> nan;
  SimulationOptions o;
  o.iterations = 3;
  const SimulationResult r = DivergenceLoop<TestType>::run(nan, o);
  CHECK(r.status.diverged);
  CHECK(r.status.iteration == 1);
  CHECK(r.status.reason == "non-finite torque");
  CHECK(r.status.t == Approx(0.5));
  CHECK(r.iterations.rows() == 1);  // the partial lap keeps its row
}

TEST_CASE("simulate checks the task's and the gains' joint counts against the arm's", "[simulator]") {
  NanAfterHalfSecond<fdcmac::ArmDynamics> nan;
  PlantT<ArmDynamics> plant(UrdfArm::from_file(robot("three_link_planar.urdf"), Eigen::Vector3d::Zero()));
  SimulationOptions o;
  o.iterations = 3;
  CHECK_THROWS_WITH(simulate(plant, swing(VecX::Zero(2), VecX::Ones(2), 1.0), nan, o),
                    Contains("the task has 2 joint references") && Contains("has 3 joints"));
  CHECK_THROWS_WITH(ComputedTorqueT<ArmDynamics>(UrdfArm::from_file(robot("three_link_planar.urdf"), Eigen::Vector3d::Zero()),
                                    ComputedTorqueParamsT<ArmDynamics>{VecX::Ones(2), VecX::Ones(3), true}),
                    Contains("kp has 2 entries, the arm has 3 joints"));
  CHECK_THROWS_WITH(PdT<ArmDynamics>(UrdfArm::from_file(robot("three_link_planar.urdf"), Eigen::Vector3d::Zero()),
                        PdParamsT<ArmDynamics>{VecX::Ones(3), VecX::Constant(3, -1.0), true}),
                    Contains("kv of joint 1 must be finite and > 0"));
}

// The forward CMAC in a chain's closed loop (sim/simulator, model/urdf_arm): the forward CMAC,
// method 3, runs end to end on the shipped three-link arm and the UR5 with gravity, and on the
// two-link URDF it tracks as the two-link closed form does.
using namespace fdcmac;

using fdcmac::test::robot;

namespace {


std::vector<double> column(const Table& t, const std::string& name) {
  const auto it = std::find(t.columns.begin(), t.columns.end(), name);
  REQUIRE(it != t.columns.end());
  const std::size_t c = static_cast<std::size_t>(it - t.columns.begin());
  std::vector<double> v;
  for (std::size_t r = 0; r < t.rows(); ++r) v.push_back(t.at(r, c));
  return v;
}

JointTask swing(const VecX& from, const VecX& to) {
  std::vector<JointSignal> joints;
  for (Eigen::Index i = 0; i < from.size(); ++i) joints.emplace_back(MinJerkCycle{{from(i), to(i)}, 0.2});
  return JointTask(4.0, std::move(joints));
}

ForwardCmacParamsT<ArmDynamics> method3(int n, double gain) {
  ForwardCmacParamsT<ArmDynamics> p;
  p.joints = n;
  p.gains = method_preset(3, n);
  p.G1 = p.G2 = gain * MatX::Identity(n, n);
  p.cmac_m = p.cmac_f = default_network_params(n);
  return p;
}

SimulationResult run(const std::string& file, const Eigen::Vector3d& g, const VecX& from, const VecX& to, int laps) {
  PlantT<ArmDynamics> plant(UrdfArm::from_file(robot(file), g));
  ForwardCmacT<ArmDynamics> c(UrdfArm::from_file(robot(file), g), method3(plant.joints(), 1.0));
  SimulationOptions o;
  o.iterations = laps;
  o.recorder.trace_iterations = {};
  SimulationResult r = simulate(plant, swing(from, to), c, o);
  CHECK(c.fault() == std::nullopt);
  return r;
}

}  // namespace

TEST_CASE("forward cmac: method 3 runs the three-link arm with gravity end to end", "[forward_cmac][simulator]") {
  VecX a(3), b(3);
  a << 0.3, -0.8, 0.5;
  b << 1.2, -1.6, 1.1;
  const SimulationResult r = run("three_link_planar.urdf", {0.0, -9.81, 0.0}, a, b, 4);
  REQUIRE_FALSE(r.status.diverged);
  const std::vector<double> err = column(r.iterations, "max_pos_err_m");
  CAPTURE(err);
  REQUIRE(err.size() == 4);
  for (double e : err) CHECK(std::isfinite(e));
}

TEST_CASE("forward cmac: method 3 on the UR5 with gravity ends in a recorded status", "[forward_cmac][simulator]") {
  // With the thesis's start (Ĉ_M = I, Ĉ_F = 0) and gain 1 the UR5 falls under gravity and the
  // run diverges within the first lap (measured: |q̇| > 50 rad/s at t = 0.285 s); either way
  // the run ends in a status, with finite rows.
  VecX a(6), b(6);
  a << 0.0, -1.2, 1.0, -1.4, -1.57, 0.0;
  b << 0.8, -1.6, 1.6, -0.9, -1.0, 0.6;
  PlantT<ArmDynamics> plant(UrdfArm::from_file(robot("ur5.urdf"), {0.0, 0.0, -9.81}));
  ForwardCmacT<ArmDynamics> c(UrdfArm::from_file(robot("ur5.urdf"), {0.0, 0.0, -9.81}), method3(6, 1.0));
  SimulationOptions o;
  o.iterations = 2;
  o.recorder.trace_iterations = {};
  const SimulationResult r = simulate(plant, swing(a, b), c, o);
  REQUIRE(r.iterations.rows() >= 1);
  if (r.status.diverged) CHECK_FALSE(r.status.reason.empty());
  for (double e : column(r.iterations, "max_pos_err_m")) CHECK(std::isfinite(e));
}

TEST_CASE("forward cmac: the recorder scores the learnt forward model on a chain against the true arm's M⁻¹",
          "[forward_cmac][simulator]") {
  // The score's true M⁻¹ entries in the trace are the inverse of the plant's own mass matrix at
  // the recorded state (an independent inverse: Eigen's LU here, the plant's LLᵀ there); the
  // nominal model is the plant's own description, so its estimate error is zero; and the
  // network starts at Ĉ_M = I, not the arm's M⁻¹, so the learnt model's error is not.
  const Eigen::Vector3d g(0.0, -9.81, 0.0);
  const auto arm = UrdfArm::from_file(robot("three_link_planar.urdf"), g);
  VecX a(3), b(3);
  a << 0.3, -0.8, 0.5;
  b << 1.2, -1.6, 1.1;
  PlantT<ArmDynamics> plant(UrdfArm::from_file(robot("three_link_planar.urdf"), g));
  ForwardCmacT<ArmDynamics> c(UrdfArm::from_file(robot("three_link_planar.urdf"), g), method3(3, 1.0));
  SimulationOptions o;
  o.iterations = 1;
  o.recorder.trace_iterations = {1};
  const SimulationResult r = simulate(plant, swing(a, b), c, o);
  REQUIRE_FALSE(r.status.diverged);
  for (double e : column(r.iterations, "rms_model_est_err")) CHECK(e == 0.0);
  for (double e : column(r.iterations, "rms_cmac_m_err")) CHECK(e > 0.0);
  const std::size_t rows = r.trace.rows();
  REQUIRE(rows > 100);
  for (std::size_t row : {std::size_t{0}, rows / 2, rows - 1}) {
    VecX q(3);
    for (int i = 0; i < 3; ++i) q(i) = column(r.trace, "q_" + std::to_string(i + 1) + "_rad")[row];
    const MatX minv = arm->mass_matrix(q).partialPivLu().inverse();
    for (int i = 0; i < 3; ++i) {
      for (int j = i; j < 3; ++j) {
        const std::string name = "true_minv_" + std::to_string(i + 1) + std::to_string(j + 1) + "_per_kg_m2";
        CAPTURE(row, name);
        CHECK(column(r.trace, name)[row] == Approx(minv(i, j)).epsilon(1e-9).margin(1e-12));
      }
    }
  }
}
