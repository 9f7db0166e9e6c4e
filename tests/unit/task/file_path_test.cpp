// Tests for fdcmac::PeriodicSpline and fdcmac::FilePath (lib/fdcmac/task/periodic_spline.hpp,
// file_path.hpp): the spline reproduces a known analytic curve from its samples to the
// cubic's h⁴ accuracy (the quintic Hermite's, with derivatives given), is C² and periodic,
// and the CSV reader names the row, line and column of bad input.
#include <cmath>
#include <string>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "fdcmac/task/file_path.hpp"
#include "fdcmac/task/periodic_spline.hpp"
#include "path_properties.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using namespace fdcmac;

namespace {

// A circle of radius 0.1 about (0, 1.2), once per 12 s, sampled at n equal steps
// (with its exact derivatives when `derivatives`).
std::string circle_csv(int n, bool derivatives) {
  std::string text = derivatives ? "t,x,y,dx,dy,ddx,ddy\n" : "t,x,y\n";
  const double w = 2.0 * kPi / 12.0;
  for (int i = 0; i < n; ++i) {
    const double t = 12.0 * i / n;
    const double c = std::cos(w * t), s = std::sin(w * t);
    text += fmt::format("{},{},{}", t, 0.1 * c, 1.2 + 0.1 * s);
    if (derivatives) text += fmt::format(",{},{},{},{}", -0.1 * w * s, 0.1 * w * c, -0.1 * w * w * c, -0.1 * w * w * s);
    text += "\n";
  }
  return text;
}

FilePath circle_path(int n, bool derivatives) {
  FilePathParams p;
  p.samples = parse_path_samples(circle_csv(n, derivatives), "circle.csv");
  return FilePath(p);
}

}  // namespace

TEST_CASE("PeriodicSpline interpolates its samples and is C2 across the period", "[task][paths]") {
  const std::vector<double> t{0.0, 0.7, 1.5, 2.1, 3.4};
  const std::vector<double> y{1.0, -0.5, 0.25, 2.0, 0.0};
  const PeriodicSpline s(t, y, 4.0);
  for (std::size_t i = 0; i < t.size(); ++i) CHECK_THAT(s.at(t[i]).s, WithinAbs(y[i], 1e-14));
  // Periodic: the value and both derivatives match at t_0 and t_0 + T (approached from below).
  const double e = 1e-9;
  CHECK_THAT(s.at(4.0 - e).s, WithinAbs(s.at(0.0).s, 1e-7));
  CHECK_THAT(s.at(4.0 - e).ds, WithinAbs(s.at(0.0).ds, 1e-7));
  CHECK_THAT(s.at(4.0 - e).dds, WithinAbs(s.at(0.0).dds, 1e-7));
  // C² at the inner knots too.
  for (std::size_t i = 1; i < t.size(); ++i) {
    CAPTURE(i);
    CHECK_THAT(s.at(t[i] - e).ds, WithinAbs(s.at(t[i] + e).ds, 1e-7));
    CHECK_THAT(s.at(t[i] - e).dds, WithinAbs(s.at(t[i] + e).dds, 1e-6));
  }
  // A constant is reproduced exactly (all M_i = 0).
  const PeriodicSpline flat(t, std::vector<double>(5, 0.3), 4.0);
  CHECK_THAT(flat.at(1.1).s, WithinAbs(0.3, 1e-15));
  CHECK_THAT(flat.at(1.1).dds, WithinAbs(0.0, 1e-15));
  CHECK_THROWS_WITH(PeriodicSpline({0.0, 1.0}, {0.0, 1.0}, 2.0), Contains("at least 3 samples"));
  CHECK_THROWS_WITH(PeriodicSpline({0.0, 1.0, 1.0}, {0.0, 1.0, 2.0}, 2.0), Contains("sample 2 at t = 1"));
}

TEST_CASE("FilePath reproduces a sampled circle to the spline's accuracy", "[task][paths]") {
  // Cubic spline of a sinusoid of angular rate w sampled every h: position error ≤ (5/384) h⁴
  // r w⁴ = 6e-10 m at 240 samples (h = 0.05 s, w = 0.524 rad/s, r = 0.1 m); measured 1.2e-10 m,
  // 7.5e-9 m/s, 1.6e-6 m/s². With the exact derivatives given (quintic Hermite, O(h⁶)): 8.7e-16 m
  // (rounding), 5.3e-14 m/s, 6.7e-12 m/s². The bounds are 6–15× the measured errors.
  const double w = 2.0 * kPi / 12.0;
  for (bool derivatives : {false, true}) {
    CAPTURE(derivatives);
    const FilePath path = circle_path(240, derivatives);
    double e_p = 0, e_dp = 0, e_ddp = 0;
    for (int i = 0; i < 997; ++i) {
      const double t = 12.0 * (i + 0.5) / 997.0;
      const CartesianReference c = path.cartesian(t);
      const Vec2 p(0.1 * std::cos(w * t), 1.2 + 0.1 * std::sin(w * t));
      const Vec2 dp(-0.1 * w * std::sin(w * t), 0.1 * w * std::cos(w * t));
      e_p = std::max(e_p, (c.p - p).norm());
      e_dp = std::max(e_dp, (c.dp - dp).norm());
      e_ddp = std::max(e_ddp, (c.ddp + w * w * (p - Vec2(0.0, 1.2))).norm());
    }
    CAPTURE(e_p, e_dp, e_ddp);
    CHECK(e_p < (derivatives ? 1e-14 : 1e-9));
    CHECK(e_dp < (derivatives ? 1e-12 : 5e-8));
    CHECK(e_ddp < (derivatives ? 1e-10 : 1e-5));
    fdcmac::test::PathTolerances tol;
    tol.ddp = 1e-6;  // the cubic's p̈ is piecewise linear: FD of ṗ across a knot is off by O(h·jump)
    fdcmac::test::check_path_properties(path, ArmParams{}, fdcmac::test::spread_times(12.0, 20), tol);
  }
}

TEST_CASE("parse_path_samples names the row, line and column of bad input", "[task][paths]") {
  CHECK_THROWS_WITH(parse_path_samples("t,x,z\n0,0,1\n", "p.csv"), Contains("p.csv: line 1: expected the header"));
  CHECK_THROWS_WITH(parse_path_samples("t,x,y\n0,0,1.1\n1,zero,1.2\n2,0,1\n", "p.csv"),
                    Contains("p.csv: data row 2 (line 3), column 'x': expected a finite number, got 'zero'"));
  CHECK_THROWS_WITH(parse_path_samples("t,x,y\n0,0,1.1\n1,0\n", "p.csv"), Contains("p.csv: ") && Contains("data row 2"));
  CHECK_THROWS_WITH(parse_path_samples("t,x,y\n0,0,1.1\n2,0,1.2\n1.5,0,1\n", "p.csv"),
                    Contains("data row 3 (line 4), column 't': expected times strictly increasing, got 1.5 after 2"));
  CHECK_THROWS_WITH(parse_path_samples("t,x,y\n0,0,1.1\n1,0,1.2\n", "p.csv"), Contains("at least 3 data rows, got 2"));
  CHECK_THROWS_WITH(parse_path_samples("t,x,y\n-1,0,1.1\n1,0,1.2\n2,0,1\n", "p.csv"), Contains("expected t >= 0"));
  FilePathParams p;
  p.samples = parse_path_samples("t,x,y\n0,0,1.1\n6,0.1,1.2\n12,0,1.3\n", "p.csv");
  CHECK_THROWS_WITH(FilePath(p), Contains("last sample at t = 12 s is not before the lap end"));
}
