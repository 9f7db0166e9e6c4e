// Tests for the Cartesian paths of lib/fdcmac/task/ (circle_path, figure_eight_path, lap_phase,
// polygon_path, side_profile, waypoints_path, random_path) and the load-time check
// (path_check): closed forms, finite differences, periodicity and the errors.
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>

#include <catch2/catch.hpp>

#include "fdcmac/task/circle_path.hpp"
#include "fdcmac/task/figure_eight_path.hpp"
#include "fdcmac/task/path_check.hpp"
#include "fdcmac/task/path_ik.hpp"
#include "fdcmac/task/polygon_path.hpp"
#include "fdcmac/task/random_path.hpp"
#include "fdcmac/task/square_task.hpp"
#include "fdcmac/task/waypoints_path.hpp"
#include "path_properties.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using namespace fdcmac;
using fdcmac::test::check_c2_across_lap;
using fdcmac::test::check_path_properties;
using fdcmac::test::spread_times;

TEST_CASE("CirclePath at constant speed stays on the circle at speed 2 pi r / T", "[task][paths]") {
  CircleParams p;
  p.timing = LapTiming::constant_speed;
  p.radius = 0.15;
  const auto path = make_circle_path(p);
  const double speed = 2.0 * kPi * 0.15 / 12.0;
  for (double t : spread_times(12.0, 40)) {
    CAPTURE(t);
    const CartesianReference c = path->cartesian(t);
    CHECK_THAT((c.p - p.center).norm(), WithinAbs(0.15, 1e-15));
    CHECK_THAT(c.dp.norm(), WithinAbs(speed, 1e-15));
    CHECK_THAT(c.ddp.norm(), WithinAbs(speed * speed / 0.15, 1e-15));  // centripetal v²/r
    CHECK_THAT(c.dp.dot(c.p - p.center), WithinAbs(0.0, 1e-15));       // tangent
  }
  // Quarter lap counter-clockwise from angle 0: at the top of the circle.
  check_path_properties(*path, ArmParams{}, spread_times(12.0, 25));
  check_c2_across_lap(*path);
  const CartesianReference top = path->cartesian(3.0);
  CHECK_THAT(top.p(0), WithinAbs(0.0, 1e-15));
  CHECK_THAT(top.p(1), WithinAbs(1.35, 1e-15));
}

TEST_CASE("CirclePath rest to rest starts and ends each lap at rest", "[task][paths]") {
  CircleParams p;
  p.start_angle = -0.75 * kPi;
  p.counter_clockwise = false;
  const auto path = make_circle_path(p);
  const CartesianReference start = path->cartesian(0.0);
  CHECK_THAT(start.p(0), WithinAbs(0.1 * std::cos(-0.75 * kPi), 1e-15));
  CHECK(start.dp == Vec2::Zero());
  CHECK(start.ddp == Vec2::Zero());
  // Half way: the opposite point, at the min-jerk peak speed 2π r · (15/8) / T.
  const CartesianReference mid = path->cartesian(6.0);
  CHECK_THAT((mid.p - p.center + (start.p - p.center)).norm(), WithinAbs(0.0, 1e-15));
  CHECK_THAT(mid.dp.norm(), WithinAbs(2.0 * kPi * 0.1 * 1.875 / 12.0, 1e-15));
  check_path_properties(*path, ArmParams{}, spread_times(12.0, 25));
  check_c2_across_lap(*path);
}

TEST_CASE("FigureEightPath lies on the lemniscate of Gerono", "[task][paths]") {
  FigureEightParams p;
  p.half_width = 0.12;
  for (LapTiming timing : {LapTiming::constant_speed, LapTiming::rest_to_rest}) {
    p.timing = timing;
    const auto path = make_figure_eight_path(p);
    for (double t : spread_times(12.0, 40)) {
      CAPTURE(t);
      // x⁴ = a² (x² − y²) about the centre.
      const Vec2 d = path->cartesian(t).p - p.center;
      CHECK_THAT(std::pow(d(0), 4), WithinAbs(0.12 * 0.12 * (d(0) * d(0) - d(1) * d(1)), 1e-17));
    }
    // Crosses the centre at the lap start and half way (θ = π for both timings); at constant
    // speed x is at its extreme +a at a quarter lap (θ = π/2).
    CHECK((path->cartesian(0.0).p - p.center).norm() < 1e-15);
    CHECK((path->cartesian(6.0).p - p.center).norm() < 1e-15);
    if (timing == LapTiming::constant_speed) CHECK_THAT(path->cartesian(3.0).p(0), WithinAbs(0.12, 1e-15));
    check_path_properties(*path, ArmParams{}, spread_times(12.0, 25));
    check_c2_across_lap(*path);
  }
}

TEST_CASE("PolygonPath through the square's corners is the square", "[task][paths]") {
  const SquareTask square(SquareTaskParams{}, ArmParams{});
  PolygonParams p;
  for (int k = 0; k < 4; ++k) p.corners.push_back(square.corner(k));
  const auto polygon = make_polygon_path(p);
  CHECK(polygon->lap_time() == 12.0);
  for (int i = 0; i <= 1200; ++i) {
    const double t = 0.01 * i;
    CAPTURE(t);
    const CartesianReference a = square.cartesian(t);
    const CartesianReference b = polygon->cartesian(t);
    CHECK((a.p - b.p).cwiseAbs().maxCoeff() < 1e-15);
    CHECK((a.dp - b.dp).cwiseAbs().maxCoeff() < 1e-15);
    CHECK((a.ddp - b.ddp).cwiseAbs().maxCoeff() < 1e-15);
  }
}

TEST_CASE("PolygonPath stops at every corner of a triangle", "[task][paths]") {
  PolygonParams p;
  p.corners = {Vec2(-0.1, 1.1), Vec2(0.15, 1.15), Vec2(0.0, 1.35)};
  p.section_time = 1.5;
  const auto path = make_polygon_path(p);
  CHECK(path->lap_time() == 13.5);
  for (int k = 0; k < 3; ++k) {
    const CartesianReference c = path->cartesian(4.5 * k);
    CAPTURE(k);
    CHECK((c.p - p.corners[static_cast<std::size_t>(k)]).norm() < 1e-15);
    CHECK(c.dp.norm() < 1e-15);
  }
  // Mid side 2 (corner 2 → 3): the midpoint, at cruise speed a T = L / (2T).
  const double length = (p.corners[2] - p.corners[1]).norm();
  CHECK((path->cartesian(4.5 + 2.25).p - 0.5 * (p.corners[1] + p.corners[2])).norm() < 1e-15);
  CHECK_THAT(path->cartesian(4.5 + 2.25).dp.norm(), WithinAbs(length / 3.0, 1e-15));
  // p̈ jumps at section boundaries (every 1.5 s): test between them.
  std::vector<double> times;
  for (int n = 0; n < 9; ++n) times.push_back(1.5 * n + 0.75);
  check_path_properties(*path, ArmParams{}, times);
  CHECK_THROWS_WITH(make_polygon_path(PolygonParams{{Vec2(0, 1.2), Vec2(0.1, 1.2)}, 1.0}), Contains("at least 3 corners"));
  CHECK_THROWS_WITH(make_polygon_path(PolygonParams{{Vec2(0, 1.2), Vec2(0, 1.2), Vec2(0.1, 1.2)}, 1.0}),
                    Contains("corners 1 and 2 are the same point"));
}

TEST_CASE("WaypointsPath with profile stop stops at each point at its time with zero velocity and acceleration", "[task][paths]") {
  WaypointsParams p;
  p.points = {Vec2(-0.1, 1.1), Vec2(0.1, 1.15), Vec2(0.05, 1.3), Vec2(-0.12, 1.25)};
  p.times = {0.0, 2.0, 5.0, 7.5};
  p.period = 10.0;
  p.profile = WaypointsProfile::stop;  // the spline profile (the default) is tested in waypoints_spline_test.cpp
  const WaypointsPath path(p);
  for (std::size_t i = 0; i < 4; ++i) {
    CAPTURE(i);
    const CartesianReference c = path.cartesian(p.times[i]);
    CHECK((c.p - p.points[i]).norm() < 1e-15);
    CHECK(c.dp.norm() < 1e-15);
    CHECK(c.ddp.norm() < 1e-15);
  }
  // Mid segment 2 → 3 (2 s to 5 s): the midpoint at the min-jerk peak speed (15/8)·|D|/Δ.
  const Vec2 d = p.points[2] - p.points[1];
  CHECK((path.cartesian(3.5).p - 0.5 * (p.points[1] + p.points[2])).norm() < 1e-15);
  CHECK_THAT(path.cartesian(3.5).dp.norm(), WithinAbs(1.875 * d.norm() / 3.0, 1e-15));
  check_path_properties(path, ArmParams{}, spread_times(10.0, 30));
  check_c2_across_lap(path);
}

TEST_CASE("WaypointsPath refuses fewer than 3 points and bad times", "[task][paths]") {
  WaypointsParams p;
  p.points = {Vec2(0, 1.1), Vec2(0.1, 1.2)};
  p.times = {0.0, 3.0};
  CHECK_THROWS_WITH(WaypointsPath(p), Contains("at least 3 points, got 2"));
  p.points.push_back(Vec2(0, 1.3));
  p.times = {0.0, 3.0, 3.0};
  CHECK_THROWS_WITH(WaypointsPath(p), Contains("times must increase") && Contains("point 2 at 3 s, then 3 s"));
  p.times = {0.0, 3.0, 12.0};
  CHECK_THROWS_WITH(WaypointsPath(p), Contains("point 3 at 12 s, then 12 s"));
  p.times = {1.0, 3.0, 6.0};
  CHECK_THROWS_WITH(WaypointsPath(p), Contains("first point's time must be 0"));
}

TEST_CASE("random_waypoints is seeded, inside its disk, ordered by angle and at equal times", "[task][paths]") {
  RandomPathParams p;
  p.count = 7;
  p.seed = 42;
  const WaypointsParams a = random_waypoints(p);
  const WaypointsParams b = random_waypoints(p);
  CHECK(a.profile == WaypointsProfile::stop);  // rest at every point, as the stored f_* results were made
  REQUIRE(a.points.size() == 7);
  double last_angle = -10.0;
  for (std::size_t i = 0; i < 7; ++i) {
    CAPTURE(i);
    CHECK(a.points[i] == b.points[i]);
    const Vec2 d = a.points[i] - p.center;
    CHECK(d.norm() <= p.radius);
    const double angle = std::atan2(d(1), d(0)) < 0 ? std::atan2(d(1), d(0)) + 2 * kPi : std::atan2(d(1), d(0));
    CHECK(angle > last_angle);
    last_angle = angle;
    CHECK_THAT(a.times[i], WithinAbs(12.0 * static_cast<double>(i) / 7.0, 1e-15));
  }
  p.seed = 43;
  CHECK(random_waypoints(p).points[0] != a.points[0]);
  // With a start point: it comes first, then the same drawn points, from its angle on.
  p.seed = 42;
  p.has_start = true;
  p.start = Vec2(-0.1, 1.1);  // angle −3π/4 about the centre
  const WaypointsParams s = random_waypoints(p);
  REQUIRE(s.points.size() == 8);
  CHECK(s.points[0] == p.start);
  auto turn = [](const Vec2& q) {
    const double a = std::atan2(q(1) - 1.2, q(0)) + 0.75 * kPi;
    return a < 0 ? a + 2 * kPi : a;
  };
  for (std::size_t i = 2; i < 8; ++i) CHECK(turn(s.points[i]) > turn(s.points[i - 1]));
  for (const Vec2& q : a.points) CHECK(std::find(s.points.begin(), s.points.end(), q) != s.points.end());
  p.count = 2;
  CHECK_THROWS_WITH(random_waypoints(p), Contains("at least 3 points"));
}

TEST_CASE("check_path names the first bad time and point", "[task][paths]") {
  CircleParams p;
  p.timing = LapTiming::constant_speed;
  const PathLimits limits;
  CHECK_NOTHROW(check_path(TwoLinkIkPath(make_circle_path(p), ArmParams{}), limits));
  // Out of reach: the arm reaches L1 + L2 = 2 m; the start point (0.1, 2.5) is beyond it.
  p.center = Vec2(0.0, 2.5);
  CHECK_THROWS_WITH(check_path(TwoLinkIkPath(make_circle_path(p), ArmParams{}), limits),
                    Contains("at t = 0 s, p = (0.1, 2.5) m: not reachable"));
  // Near the stretched arm: the top of this circle is at |p| = 1.9999 m, where
  // cos q2 = (|p|² − 2)/2 = 0.9998, |sin q2| = 0.02 < 0.05; it starts at |p| = 1.903 m.
  p.center = Vec2(0.0, 1.9);
  p.radius = 0.0999;
  CHECK_THROWS_WITH(check_path(TwoLinkIkPath(make_circle_path(p), ArmParams{}), limits), Contains("too near the singularity"));
  // Too fast: a 0.1 m circle in 0.5 s runs at 1.26 m/s.
  p = CircleParams{};
  p.timing = LapTiming::constant_speed;
  p.period = 0.5;
  CHECK_THROWS_WITH(check_path(TwoLinkIkPath(make_circle_path(p), ArmParams{}), limits), Contains("at t = 0 s, p = (0.1, 1.2) m: speed"));
  // The acceleration limit: 1.26²/0.1 = 15.8 m/s² > 10 at a raised speed limit.
  PathLimits fast;
  fast.max_speed = 2.0;
  CHECK_THROWS_WITH(check_path(TwoLinkIkPath(make_circle_path(p), ArmParams{}), fast), Contains("acceleration") && Contains("max_accel = 10"));
}
