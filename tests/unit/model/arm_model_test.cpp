// ArmTraits (lib/fdcmac/model/arm_model.hpp): the two-link instantiation keeps the thesis's
// fixed-size types (its arithmetic depends on them: fixed-size Eigen kernels), a chain's are dynamic.
#include <type_traits>

#include <catch2/catch.hpp>

#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/arm_dynamics.hpp"
#include "fdcmac/model/arm_model.hpp"

using namespace fdcmac;

TEST_CASE("ArmTraits: the closed-form arm has two joints and fixed sizes, a chain dynamic ones", "[arm_model]") {
  STATIC_REQUIRE(ArmTraits<Arm>::kJoints == 2);
  STATIC_REQUIRE(std::is_same_v<ArmVec<Arm>, Eigen::Matrix<double, 2, 1>>);
  STATIC_REQUIRE(std::is_same_v<ArmMat<Arm>, Eigen::Matrix<double, 2, 2>>);
  STATIC_REQUIRE(std::is_same_v<ArmState<Arm>, Eigen::Matrix<double, 4, 1>>);
  STATIC_REQUIRE(ArmTraits<ArmDynamics>::kJoints == Eigen::Dynamic);
  STATIC_REQUIRE(std::is_same_v<ArmVec<ArmDynamics>, Eigen::Matrix<double, Eigen::Dynamic, 1>>);
  STATIC_REQUIRE(std::is_same_v<ArmMat<ArmDynamics>, Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic>>);
  STATIC_REQUIRE(std::is_same_v<ArmState<ArmDynamics>, Eigen::Matrix<double, Eigen::Dynamic, 1>>);
  // The tool position: the plane's x, y for the planar closed form, the base frame's x, y, z for a chain.
  STATIC_REQUIRE(std::is_same_v<ArmPoint<Arm>, Eigen::Matrix<double, 2, 1>>);
  STATIC_REQUIRE(std::is_same_v<ArmPoint<ArmDynamics>, Eigen::Matrix<double, 3, 1>>);
}

TEST_CASE("zero_joints: two zeros for the closed-form arm, n for a chain", "[arm_model]") {
  const Vec2 two = zero_joints<ArmVec<Arm>>(7);  // the count is the type's
  CHECK(two(0) == 0.0);
  CHECK(two(1) == 0.0);
  const VecX five = zero_joints<ArmVec<ArmDynamics>>(5);
  REQUIRE(five.size() == 5);
  for (int j = 0; j < 5; ++j) CHECK(five(j) == 0.0);
  CHECK(zero_joints<VecX>(0).size() == 0);
}
