// arm_reach (model/arm_reach): the sum of the link lengths on the planar arms (closed forms), and
// on the UR5 a bound that the tool's distance from joint 1's axis never exceeds (sampled) and that
// is no looser than the arm's own link lengths add up to.
#include "fdcmac/model/arm_reach.hpp"

#include <cmath>
#include <random>

#include <catch2/catch.hpp>

#include "fdcmac/model/two_link_dynamics.hpp"
#include "fdcmac/model/types.hpp"
#include "fdcmac/model/urdf_arm.hpp"
#include "robot_files.hpp"

using Catch::Matchers::WithinAbs;
using fdcmac::arm_reach;
using fdcmac::VecX;

TEST_CASE("arm_reach: the planar arms reach the sum of their link lengths", "[arm_reach]") {
  fdcmac::ArmParams thesis;  // Table 4.2: L1 = L2 = 1 m
  CHECK_THAT(arm_reach(fdcmac::TwoLinkDynamics(thesis)), WithinAbs(2.0, 1e-15));
  fdcmac::ArmParams other;
  other.l1 = 0.7;
  other.l2 = 0.45;
  CHECK_THAT(arm_reach(fdcmac::TwoLinkDynamics(other)), WithinAbs(1.15, 1e-15));
  const auto three = fdcmac::UrdfArm::from_file(fdcmac::test::robot("three_link_planar.urdf"), Eigen::Vector3d::Zero());
  CHECK_THAT(arm_reach(*three), WithinAbs(0.5 + 0.4 + 0.3, 1e-14));
}

TEST_CASE("arm_reach: on the UR5 a bound of the tool's distance from joint 1's axis", "[arm_reach]") {
  const auto ur5 = fdcmac::UrdfArm::from_file(fdcmac::test::robot("ur5.urdf"), Eigen::Vector3d::Zero());
  const double reach = arm_reach(*ur5);
  // UR's DH lengths: a2 + a3 = 0.81725 m of upper arm and forearm, plus the wrist offsets.
  CHECK(reach > 0.81725);
  CHECK(reach < 0.81725 + 0.10915 + 0.09465 + 0.0823 + 0.089159 + 1e-12);
  // Joint 1's axis is the base's z through the origin, f_1 the origin: the tool never leaves the
  // ball of radius R about it.
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-fdcmac::kPi, fdcmac::kPi);
  double farthest = 0.0;
  for (int k = 0; k < 2000; ++k) {
    VecX q(6);
    for (int j = 0; j < 6; ++j) q(j) = angle(rng);
    farthest = std::max(farthest, ur5->tool_pose(q).translation().norm());
  }
  CAPTURE(reach, farthest);
  CHECK(farthest <= reach);
  CHECK(farthest > 0.8 * reach);  // and it is not a loose bound
}

TEST_CASE("arm_reach: a prismatic joint has no kinematic reach", "[arm_reach]") {
  const char* xml = R"(<?xml version="1.0"?>
<robot name="slide">
  <link name="base"/>
  <joint name="slide" type="prismatic"><parent link="base"/><child link="carriage"/><axis xyz="1 0 0"/>
    <limit lower="0" upper="1" effort="10" velocity="1"/></joint>
  <link name="carriage"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
</robot>
)";
  const auto arm = fdcmac::UrdfArm::from_string(xml, "slide", Eigen::Vector3d::Zero());
  CHECK(std::isinf(arm_reach(*arm)));
}
