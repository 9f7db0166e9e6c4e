// arm_reach (model/arm_reach): the sum of the link lengths on the planar arms (closed forms), on
// the UR5 the stretched arm's reach computed by hand from the URDF numbers (and never exceeded,
// sampled), and a prismatic joint's travel.
#include "fdcmac/model/arm_reach.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <string>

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

TEST_CASE("arm_reach: on the UR5 the stretched arm's reach from the URDF numbers", "[arm_reach]") {
  const auto ur5 = fdcmac::UrdfArm::from_file(fdcmac::test::robot("ur5.urdf"), Eigen::Vector3d::Zero());
  const double reach = arm_reach(*ur5);
  // By hand from ur5.urdf's joint origins (UR's DH table): at q = 0 joint 1's axis is the base z,
  // joints 2–4 are parallel (base y) at height d1 = 0.089159, a2 = 0.425 and a3 = 0.39225 apart
  // along x; joint 5's axis (z) meets joint 4's d4 = 0.10915 along y, joint 6's (y) meets joint
  // 5's d5 = 0.09465 below that, and the tool lies d6 = 0.0823 further along joint 6's axis. The
  // shortest chain of points on successive axes runs straight from joint 1's axis (at height d1)
  // to the point where the axes of joints 4 and 5 meet (its points on axes 2 and 3 on that line),
  // then straight to the tool (its point on axis 6 the tool itself):
  const double a23 = 0.425 + 0.39225, d4 = 0.10915, d5 = 0.09465, d6 = 0.0823;
  const double by_hand = std::hypot(a23, d4) + std::hypot(d5, d6);  // 0.94993 m
  CAPTURE(reach, by_hand);
  CHECK_THAT(reach, WithinAbs(by_hand, 1e-9));
  CHECK(reach >= by_hand - 1e-12);  // no valid bound of this form is smaller
  // The tool never leaves the ball of that radius about (0, 0, d1), a point of joint 1's axis,
  // and the stretched pose comes within 2 % of it: from q = 0 (the arm along −x, the d5 link down)
  // wrist 1 turned by ±π/2 puts the d5 link in the arm's line, d4 and d6 across it, at
  // √((a2 + a3 + d5)² + (d4 + d6)²) = 0.93178 m (the bound cannot follow the bend at joint 5,
  // whose axis fixes where the chain of points crosses it).
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-fdcmac::kPi, fdcmac::kPi);
  const Eigen::Vector3d f1(0, 0, 0.089159);
  double farthest = 0.0;
  for (int k = 0; k < 2000; ++k) {
    VecX q(6);
    for (int j = 0; j < 6; ++j) q(j) = angle(rng);
    farthest = std::max(farthest, (ur5->tool_pose(q).translation() - f1).norm());
  }
  double stretched_distance = 0.0;
  for (double q4 : {-fdcmac::kPi / 2, fdcmac::kPi / 2}) {
    VecX stretched = VecX::Zero(6);
    stretched(3) = q4;
    stretched_distance = std::max(stretched_distance, (ur5->tool_pose(stretched).translation() - f1).norm());
  }
  CAPTURE(farthest, stretched_distance);
  CHECK(farthest <= reach);
  CHECK(stretched_distance <= reach);
  CHECK_THAT(stretched_distance, WithinAbs(std::hypot(a23 + d5, d4 + d6), 1e-12));
  CHECK(stretched_distance > 0.98 * reach);  // a tight bound
}

TEST_CASE("arm_reach: a prismatic joint counts its travel, or has no kinematic reach without limits", "[arm_reach]") {
  // A slide along x (travel [−0.2, 0.6] m) carrying a 0.5 m link on a revolute joint about z.
  const auto slide = [](const char* limit) {
    const std::string xml = std::string(R"(<?xml version="1.0"?>
<robot name="slide">
  <link name="base"/>
  <joint name="slide" type="prismatic"><parent link="base"/><child link="carriage"/><axis xyz="1 0 0"/>
    )") + limit + R"(</joint>
  <link name="carriage"><inertial><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="turn" type="revolute"><parent link="carriage"/><child link="rod"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" effort="10" velocity="1"/></joint>
  <link name="rod"><inertial><origin xyz="0.25 0 0"/><mass value="1"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>
  <joint name="tool" type="fixed"><parent link="rod"/><child link="tip"/><origin xyz="0.5 0 0"/></joint>
  <link name="tip"/>
</robot>
)";
    return fdcmac::UrdfArm::from_string(xml, "slide", Eigen::Vector3d::Zero());
  };
  const auto arm = slide(R"(<limit lower="-0.2" upper="0.6" effort="10" velocity="1"/>)");
  CHECK(std::isinf(arm_reach(*arm)));  // no travel given
  // By hand: the tool is at most 0.6 m of slide plus the 0.5 m link from the base origin (the
  // revolute axis passes through the carriage, 0 from the base at q = 0).
  CHECK_THAT(arm_reach(*arm, {0.6, 0.0}), WithinAbs(1.1, 1e-12));
  VecX q(2);
  q << 0.6, 0.0;
  CHECK_THAT(arm->tool_pose(q).translation().norm(), WithinAbs(1.1, 1e-12));  // reached
  CHECK(std::isinf(arm_reach(*arm, {std::numeric_limits<double>::infinity(), 0.0})));
}
