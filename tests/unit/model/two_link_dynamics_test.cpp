// Tests for fdcmac::TwoLinkDynamics (lib/fdcmac/model/two_link_dynamics.hpp): the two-link closed
// form behind ArmDynamics, against reference_values.json (independent values), the closed-form
// kinematics and a finite-difference J̇q̇.
#include "fdcmac/model/two_link_dynamics.hpp"

#include <cmath>
#include <stdexcept>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "reference_data.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using fdcmac::ArmParams;
using fdcmac::Json;
using fdcmac::MatX;
using fdcmac::TwoLinkDynamics;
using fdcmac::VecX;
using fdcmac::test::check_close;
using fdcmac::test::kRefAbs;  // independent double-precision values: a few ulps apart
using fdcmac::test::kRefRel;
using fdcmac::test::reference_values;
using fdcmac::test::to_matrix;

namespace {

VecX vec(double a, double b) {
  VecX v(2);
  v << a, b;
  return v;
}

}  // namespace

TEST_CASE("TwoLinkDynamics matches the dynamics entries of reference_values.json", "[two_link_dynamics]") {
  const Json& entries = reference_values()["dynamics"];
  REQUIRE(entries.size() >= 6);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Json& e = entries[i];
    ArmParams p;
    p.m1 = e["m1"].get<double>();
    p.m2 = e["m2"].get<double>();
    const TwoLinkDynamics arm(p);
    const VecX q = to_matrix(e["q"]);
    const VecX dq = to_matrix(e["qdot"]);
    CAPTURE(i);
    REQUIRE(arm.joints() == 2);
    check_close(arm.mass_matrix(q), to_matrix(e["M"]), kRefRel, kRefAbs);
    check_close(arm.coriolis_centrifugal(q, dq), to_matrix(e["F_qdot"]), kRefRel, kRefAbs);
    check_close(arm.gravity(q), VecX::Zero(2), 0.0, 0.0);
    check_close(arm.bias(q, dq), to_matrix(e["F_qdot"]), kRefRel, kRefAbs);
    // q̈ at zero torque through the seam: −M⁻¹V.
    const VecX ddq = arm.mass_matrix(q).ldlt().solve(-arm.bias(q, dq));
    check_close(ddq, to_matrix(e["qddot_zero_torque"]), 1e-11, 1e-14);
  }
}

TEST_CASE("TwoLinkDynamics tool pose and Jacobian match the fk entries of reference_values.json", "[two_link_dynamics]") {
  const TwoLinkDynamics arm{ArmParams{}};  // reference uses L1 = L2 = 1
  const Json& fk = reference_values()["fk"];
  const Json& dyn = reference_values()["dynamics"];
  REQUIRE(fk.size() >= 5);
  for (std::size_t i = 0; i < fk.size(); ++i) {
    const VecX q = to_matrix(fk[i]["q"]);
    CAPTURE(i);
    const Eigen::Isometry3d pose = arm.tool_pose(q);
    const MatX x = to_matrix(fk[i]["x"]);
    check_close(pose.translation().head<2>(), x, kRefRel, kRefAbs);
    CHECK(pose.translation()(2) == 0.0);
    // Tool x axis along link 2: angle q1 + q2 about z.
    CHECK_THAT(pose.linear()(0, 0), WithinAbs(std::cos(q(0) + q(1)), 1e-15));
    CHECK_THAT(pose.linear()(1, 0), WithinAbs(std::sin(q(0) + q(1)), 1e-15));
    CHECK_THAT(pose.linear()(2, 2), WithinAbs(1.0, 1e-15));
    const MatX j = arm.jacobian(q);
    REQUIRE(j.rows() == 6);
    REQUIRE(j.cols() == 2);
    check_close(j.topRows(2), to_matrix(fk[i]["J"]), kRefRel, kRefAbs);
    check_close(j.middleRows(2, 3), MatX::Zero(3, 2), 0.0, 0.0);
    check_close(j.row(5), MatX::Ones(1, 2), 0.0, 0.0);
    // The fk entries' Jdot was computed with the qdot of the dynamics entry at the same q.
    for (std::size_t k = 0; k < dyn.size(); ++k) {
      if (to_matrix(dyn[k]["q"]) != MatX(q)) continue;
      const VecX dq = to_matrix(dyn[k]["qdot"]);
      const VecX expected = to_matrix(fk[i]["Jdot"]) * dq;
      const VecX a = arm.jacobian_dot_times_dq(q, dq);
      REQUIRE(a.size() == 6);
      check_close(a.head(2), expected, 1e-12, 1e-14);
      check_close(a.tail(4), VecX::Zero(4), 0.0, 0.0);
    }
  }
}

TEST_CASE("TwoLinkDynamics J̇q̇ agrees with a central difference of J(q(t)) q̇", "[two_link_dynamics]") {
  const TwoLinkDynamics arm{ArmParams{0.7, 1.3, 0.9, 1.2}};
  const VecX q = vec(0.4, -1.1);
  const VecX dq = vec(1.7, -0.6);
  const double h = 1e-6;
  const VecX fd = (arm.jacobian(q + h * dq) - arm.jacobian(q - h * dq)) * dq / (2.0 * h);
  check_close(arm.jacobian_dot_times_dq(q, dq), fd, 1e-7, 1e-8);
}

TEST_CASE("TwoLinkDynamics gravity is the closed form G = [p4 c1 + p5 c12, p5 c12]", "[two_link_dynamics]") {
  ArmParams p{0.6, 0.9, 1.0, 0.8, 9.81};
  const TwoLinkDynamics arm(p);
  const VecX q = vec(0.3, 0.5);
  const double p4 = (0.6 + 0.9) * 1.0 * 9.81;
  const double p5 = 0.9 * 0.8 * 9.81;
  check_close(arm.gravity(q), vec(p4 * std::cos(0.3) + p5 * std::cos(0.8), p5 * std::cos(0.8)), 1e-14, 0.0);
  const VecX dq = vec(0.2, -0.4);
  check_close(arm.bias(q, dq), arm.coriolis_centrifugal(q, dq) + arm.gravity(q), 1e-14, 1e-15);
}

TEST_CASE("TwoLinkDynamics payload adds to m2 (M22 = (m2 + m) L2²)", "[two_link_dynamics]") {
  const TwoLinkDynamics arm{ArmParams{0.6, 0.6, 1.0, 0.7}};
  const auto loaded = arm.with_payload(1.5);
  const VecX q = vec(0.2, 0.9);
  CHECK_THAT(loaded->mass_matrix(q)(1, 1), WithinAbs((0.6 + 1.5) * 0.7 * 0.7, 1e-14));
  CHECK_THAT(loaded->mass_matrix(q)(0, 0) - arm.mass_matrix(q)(0, 0),
             WithinAbs(1.5 * (1.0 + 0.49 + 2.0 * 0.7 * std::cos(0.9)), 1e-13));
  CHECK_THROWS_WITH(arm.with_payload(-1.0), Contains("payload must be finite and >= 0"));
}

TEST_CASE("TwoLinkDynamics rejects a vector of the wrong size", "[two_link_dynamics]") {
  const TwoLinkDynamics arm{ArmParams{}};
  CHECK_THROWS_WITH(arm.mass_matrix(VecX::Zero(3)), Contains("q has 3 entries"));
  CHECK_THROWS_WITH(arm.bias(VecX::Zero(2), VecX::Zero(1)), Contains("dq has 1 entries"));
  CHECK(arm.source() == "two-link closed form");
}
