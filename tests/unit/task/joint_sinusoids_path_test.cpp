// Tests for the joint sinusoids path (make_joint_sinusoids_path, lib/fdcmac/task/joint_sinusoids_path.hpp): the joint
// reference is each joint's sum of sinusoids, the Cartesian one its forward kinematics, both
// consistent with finite differences, periodic, and the period must hold whole cycles.
#include <cmath>
#include <memory>

#include <catch2/catch.hpp>

#include "fdcmac/task/joint_sinusoids_path.hpp"
#include "path_properties.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using namespace fdcmac;

namespace {

JointSinusoidsParams excitation() {
  JointSinusoidsParams p;
  p.period = 8.0;
  p.joints[0].offset = 1.2;
  p.joints[0].terms = {{0.2, 0.125, 0.0}, {0.05, 0.5, 1.0}};
  p.joints[1].offset = -1.6;
  p.joints[1].terms = {{0.3, 0.25, 0.3}};
  return p;
}

}  // namespace

TEST_CASE("JointSinusoidsPath is the sum of sinusoids per joint and its forward kinematics", "[task][paths]") {
  const std::unique_ptr<Path> made = make_joint_sinusoids_path(excitation(), ArmParams{});
  const Path& path = *made;
  CHECK(path.lap_time() == 8.0);
  // t = 2 s: joint 1 = 1.2 + 0.2 sin(π/2) + 0.05 sin(2π + 1); joint 2 = −1.6 + 0.3 sin(π + 0.3).
  const JointReference j = path.joint(2.0);
  CHECK_THAT(j.q(0), WithinAbs(1.2 + 0.2 + 0.05 * std::sin(1.0), 1e-15));
  CHECK_THAT(j.q(1), WithinAbs(-1.6 - 0.3 * std::sin(0.3), 1e-15));
  // p = [c1 + c12, s1 + s12] for unit links.
  const CartesianReference c = path.cartesian(2.0);
  CHECK_THAT(c.p(0), WithinAbs(std::cos(j.q(0)) + std::cos(j.q(0) + j.q(1)), 1e-15));
  CHECK_THAT(c.p(1), WithinAbs(std::sin(j.q(0)) + std::sin(j.q(0) + j.q(1)), 1e-15));
  fdcmac::test::check_path_properties(path, ArmParams{}, fdcmac::test::spread_times(8.0, 25));
  fdcmac::test::check_c2_across_lap(path);
}

TEST_CASE("JointSinusoidsPath refuses a period that does not hold whole cycles", "[task][paths]") {
  JointSinusoidsParams p = excitation();
  p.joints[1].terms[0].frequency = 0.3;  // 2.4 cycles in 8 s
  CHECK_THROWS_WITH(make_joint_sinusoids_path(p, ArmParams{}), Contains("joint 2 term 1") && Contains("2.4 cycles"));
  p = excitation();
  p.period = 0.0;
  CHECK_THROWS_WITH(make_joint_sinusoids_path(p, ArmParams{}), Contains("period must be finite and > 0"));
}
