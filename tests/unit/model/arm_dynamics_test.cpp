// Tests for the model operations of the seam ArmDynamics (lib/fdcmac/model/arm_dynamics.hpp)
// that the laws written once call by the closed form's names: inverse_dynamics,
// inverse_mass_matrix(_into), has_gravity. The defaults (a chain from a description) and the
// closed form's overrides (TwoLinkDynamics) against independent values: reference_values.json's
// M and V, M M⁻¹ = I, and the forward dynamics undone.
#include "fdcmac/model/arm_dynamics.hpp"

#include <catch2/catch.hpp>

#include "reference_data.hpp"
#include "robot_files.hpp"

#include "fdcmac/model/two_link_dynamics.hpp"
#include "fdcmac/model/urdf_arm.hpp"

using fdcmac::ArmDynamics;
using fdcmac::ArmParams;
using fdcmac::MatX;
using fdcmac::TwoLinkDynamics;
using fdcmac::UrdfArm;
using fdcmac::VecX;
using fdcmac::test::robot;

namespace {

VecX arm_dynamics_vec(std::initializer_list<double> v) {
  VecX out(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double x : v) out(i++) = x;
  return out;
}

// The checks every ArmDynamics passes at (q, q̇, τ): M M⁻¹ = I, and inverse_dynamics(q, q̇, q̈) = τ
// for q̈ = forward_dynamics(q, q̇, τ).
void check_model_operations(const ArmDynamics& arm, const VecX& q, const VecX& dq, const VecX& tau) {
  const Eigen::Index n = arm.joints();
  const MatX minv = arm.inverse_mass_matrix(q);
  REQUIRE(minv.rows() == n);
  REQUIRE(minv.cols() == n);
  CHECK((arm.mass_matrix(q) * minv - MatX::Identity(n, n)).cwiseAbs().maxCoeff() < 1e-12);
  MatX into = MatX::Zero(n, n);
  arm.inverse_mass_matrix_into(q, into);
  CHECK(into == minv);
  VecX ddq(n);
  arm.forward_dynamics_into(q, dq, tau, ddq);
  CHECK((arm.inverse_dynamics(q, dq, ddq) - tau).cwiseAbs().maxCoeff() < 1e-10 * (1.0 + tau.cwiseAbs().maxCoeff()));
}

}  // namespace

TEST_CASE("ArmDynamics: the model operations on a chain (the defaults) and on the closed form", "[arm_dynamics]") {
  const VecX q3 = arm_dynamics_vec({0.3, -0.8, 0.5}), dq3 = arm_dynamics_vec({0.4, -0.2, 0.7});
  const auto three = UrdfArm::from_file(robot("three_link_planar.urdf"), Eigen::Vector3d(0.0, -9.81, 0.0));
  check_model_operations(*three, q3, dq3, arm_dynamics_vec({1.5, -2.0, 0.5}));
  const auto ur5 = UrdfArm::from_file(robot("ur5.urdf"), Eigen::Vector3d(0.0, 0.0, -9.81));
  const VecX q6 = arm_dynamics_vec({0.1, -1.2, 1.0, -0.4, 0.6, 0.2}), dq6 = arm_dynamics_vec({0.3, -0.2, 0.5, 0.1, -0.4, 0.6});
  check_model_operations(*ur5, q6, dq6, arm_dynamics_vec({2.0, -30.0, 10.0, 1.0, -0.5, 0.1}));
  CHECK(ur5->has_gravity());  // the default: Ĝ is added

  ArmParams vertical;
  vertical.gravity = 9.81;
  check_model_operations(TwoLinkDynamics(ArmParams{}), q3.head(2), dq3.head(2), arm_dynamics_vec({1.5, -2.0}));
  check_model_operations(TwoLinkDynamics(vertical), q3.head(2), dq3.head(2), arm_dynamics_vec({1.5, -2.0}));
  CHECK_FALSE(TwoLinkDynamics(ArmParams{}).has_gravity());
  CHECK(TwoLinkDynamics(vertical).has_gravity());
}

TEST_CASE("ArmDynamics: inverse_dynamics is M a + V + G of reference_values.json on both two-link forms", "[arm_dynamics]") {
  // dynamics[2]: q = (1, -1), q̇ = (0.5, -0.3), m1 = m2 = 0.6, horizontal: τ = M a + V.
  const fdcmac::Json entry = fdcmac::test::reference_values()["dynamics"][2];
  const VecX q = fdcmac::test::to_vec2(entry["q"]);
  const VecX dq = fdcmac::test::to_vec2(entry["qdot"]);
  const MatX m = fdcmac::test::to_mat2(entry["M"]);
  const VecX v = fdcmac::test::to_vec2(entry["F_qdot"]);
  const VecX a = arm_dynamics_vec({0.2, -0.1});
  const VecX expected = m * a + v;
  const auto urdf = UrdfArm::from_file(robot("two_link.urdf"), Eigen::Vector3d::Zero());
  const TwoLinkDynamics closed(ArmParams{});
  for (const ArmDynamics* arm : {static_cast<const ArmDynamics*>(urdf.get()), static_cast<const ArmDynamics*>(&closed)}) {
    CAPTURE(arm->source());
    const VecX tau = arm->inverse_dynamics(q, dq, a);
    CHECK_THAT(tau(0), Catch::Matchers::WithinRel(expected(0), 1e-12));
    CHECK_THAT(tau(1), Catch::Matchers::WithinRel(expected(1), 1e-12));
    const MatX minv = arm->inverse_mass_matrix(q);
    const MatX expected_inv = m.inverse();
    CHECK((minv - expected_inv).cwiseAbs().maxCoeff() < 1e-12 * expected_inv.cwiseAbs().maxCoeff());
  }
}
