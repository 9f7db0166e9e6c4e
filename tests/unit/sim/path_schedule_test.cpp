// Tests for the path schedule and frozen learning (issue 13): simulate() switches the reference
// at the scheduled lap without resetting the state, refuses schedules it cannot run, and a
// forward_cmac with learning_until = N leaves its weights unchanged after lap N; the trained
// fraction column counts rows trained in earlier laps.
#include <cmath>
#include <memory>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "fdcmac/control/computed_torque.hpp"
#include "fdcmac/control/forward_cmac.hpp"
#include "fdcmac/control/trained_cells.hpp"
#include "fdcmac/sim/simulator.hpp"
#include "fdcmac/task/circle_path.hpp"
#include "fdcmac/task/path_ik.hpp"
#include "fdcmac/task/square_task.hpp"
#include "forward_cmac_fixture.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;

namespace {

SimulationOptions laps(int n) {
  SimulationOptions o;
  o.iterations = n;
  o.recorder.trace_iterations = {1, 2, 3};
  o.recorder.trace_stride = 100;
  return o;
}

}  // namespace

TEST_CASE("simulate: a path schedule switches the reference at the lap and keeps the state", "[sim][paths]") {
  const ArmParams arm;
  const SquareTask square(SquareTaskParams{}, arm);
  CircleParams cp;
  cp.start_angle = -0.75 * kPi;
  cp.radius = 0.1 * std::sqrt(2.0);  // starts at the square's first corner (−0.1, 1.1)
  const TwoLinkIkPath circle(make_circle_path(cp), arm);
  Plant plant(arm);
  ComputedTorque ct(Arm(arm), ComputedTorqueParams{});
  const SimulationResult r = simulate(plant, {{1, &square}, {2, &circle}, {3, &square}}, ct, laps(3));
  REQUIRE_FALSE(r.status.diverged);
  const Table& tr = r.trace;
  const std::size_t it = tr.column("iteration"), t = tr.column("t_s"), x = tr.column("x_des_m"), y = tr.column("y_des_m");
  int checked[4] = {0, 0, 0, 0};
  for (std::size_t row = 0; row < tr.rows(); ++row) {
    const int lap = static_cast<int>(tr.at(row, it));
    const Path& path = lap == 2 ? static_cast<const Path&>(circle) : static_cast<const Path&>(square);
    const Vec2 expected = path.cartesian(tr.at(row, t) - 12.0 * (lap - 1)).p;
    CAPTURE(lap, tr.at(row, t));
    CHECK(std::abs(tr.at(row, x) - expected(0)) < 1e-12);
    CHECK(std::abs(tr.at(row, y) - expected(1)) < 1e-12);
    ++checked[lap];
  }
  CHECK(checked[1] == 120);
  CHECK(checked[2] == 120);
  CHECK(checked[3] == 120);
  // Computed torque with the exact model tracks either path: the state carried on smoothly.
  const Table& its = r.iterations;
  for (std::size_t lap = 0; lap < 3; ++lap) CHECK(its.at(lap, its.column("max_pos_err_m")) < 1e-4);
}

TEST_CASE("simulate: refuses a schedule with different lap times or out of order", "[sim][paths]") {
  const ArmParams arm;
  const SquareTask square(SquareTaskParams{}, arm);
  CircleParams cp;
  cp.period = 10.0;
  const TwoLinkIkPath circle(make_circle_path(cp), arm);
  Plant plant(arm);
  ComputedTorque ct(Arm(arm), ComputedTorqueParams{});
  CHECK_THROWS_WITH(simulate(plant, {{1, &square}, {2, &circle}}, ct, laps(2)), Contains("has a lap of 10 s"));
  CHECK_THROWS_WITH(simulate(plant, {{1, &square}, {1, &square}}, ct, laps(2)), Contains("increasing laps"));
  CHECK_THROWS_WITH(simulate(plant, {{2, &square}}, ct, laps(2)), Contains("must start at lap 1"));
}

TEST_CASE("forward_cmac with learning_until freezes its weights after that lap", "[sim][paths]") {
  const ArmParams arm;
  const SquareTask square(SquareTaskParams{}, arm);
  const ControlInput probe = test::input_at(square, 2.5, Vec2(0.01, -0.02));
  auto estimate_after = [&](int n, long long until) {
    ForwardCmacParams p = test::small_params(3);
    p.learning_until = until;
    p.trained_fraction = true;
    ForwardCmac c(Arm(arm), p);
    Plant plant(arm);
    const SimulationResult r = simulate(plant, square, c, laps(n));
    REQUIRE_FALSE(r.status.diverged);
    c.compute(probe);  // the view holds Ĉ_M at the probe from the weights before this step's update
    return std::make_pair(Eigen::Vector3d(c.forward_model().cmac_minv), r.iterations);
  };
  const auto [one_lap, its1] = estimate_after(1, 0);
  const auto [frozen, its_frozen] = estimate_after(3, 1);
  const auto [learning, its_learning] = estimate_after(3, 0);
  // Frozen after lap 1: laps 2 and 3 change nothing, bit for bit; learning on changes it.
  CHECK(frozen == one_lap);
  CHECK(learning != one_lap);
  // Lap 1 visits untrained rows; lap 2 repeats lap 1's path, so every row it visits was trained
  // in lap 1 (as long as the state stays near the reference, which it does here).
  const std::size_t col = its_learning.column("cmac_m_trained_fraction");
  CHECK(its_learning.at(0, col) == 0.0);
  CHECK(its_learning.at(1, col) > 0.99);
  CHECK(its_frozen.at(2, col) > 0.99);  // frozen: what was trained in lap 1 stays trained
}

TEST_CASE("TrainedCells counts rows trained in earlier laps only", "[paths]") {
  TrainedCells cells(8);
  CmacActivation a;
  a.count = 2;
  a.row[0] = 1;
  a.row[1] = 5;
  cells.visit(a, true);   // lap 1: trains rows 1 and 5; nothing trained before
  cells.visit(a, true);
  CHECK(cells.fraction() == 0.0);
  cells.start_lap();
  a.row[1] = 6;            // lap 2: row 1 trained earlier, row 6 not
  cells.visit(a, false);
  CHECK(cells.fraction() == 0.5);
  cells.start_lap();
  cells.visit(a, false);   // row 6 was visited but not trained in lap 2
  CHECK(cells.fraction() == 0.5);
}
