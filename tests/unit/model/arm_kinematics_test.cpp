// Tests for the arm kinematics (lib/fdcmac/model/arm_kinematics.hpp): reference values, IK∘FK on the
// SPEC §2 branch, J and J̇ against finite differences, and the IK error cases.
#include "fdcmac/model/arm_kinematics.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "reference_data.hpp"

using Catch::Matchers::Contains;
using fdcmac::ArmParams;
using fdcmac::kPi;
using fdcmac::Mat2;
using fdcmac::Vec2;
using fdcmac::Json;
using fdcmac::test::check_close;
using fdcmac::test::reference_values;
using fdcmac::test::to_mat2;
using fdcmac::test::to_vec2;

namespace {

using fdcmac::test::kRefAbs;
using fdcmac::test::kRefRel;

// The "fk" entries give Jdot but not the joint rates it was computed with; they are the qdot
// of the "dynamics" entry at the same q (checked: with that qdot all Jdot entries match).
Vec2 qdot_for(const Vec2& q) {
  const Json& dyn = reference_values()["dynamics"];
  for (std::size_t i = 0; i < dyn.size(); ++i) {
    if (to_vec2(dyn[i]["q"]) == q) return to_vec2(dyn[i]["qdot"]);
  }
  FAIL(fmt::format("no dynamics entry with q = ({}, {})", q(0), q(1)));
  return Vec2::Zero();
}

}  // namespace

TEST_CASE("Kinematics match the fk entries of reference_values.json", "[kinematics]") {
  const ArmParams arm;  // reference uses L1 = L2 = 1
  const Json& entries = reference_values()["fk"];
  REQUIRE(entries.size() >= 5);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Vec2 q = to_vec2(entries[i]["q"]);
    const Vec2 dq = qdot_for(q);
    CAPTURE(i, fmt::format("q = ({}, {}), qdot = ({}, {})", q(0), q(1), dq(0), dq(1)));
    check_close(fdcmac::forward_kinematics(arm, q), to_vec2(entries[i]["x"]), kRefRel, kRefAbs);
    // The angle-sum form (from sin q2, cos q2) against the same reference values.
    const fdcmac::SinCos t2{std::sin(q(1)), std::cos(q(1))};
    check_close(fdcmac::forward_kinematics(arm, q, t2), to_vec2(entries[i]["x"]), kRefRel, kRefAbs);
    check_close(fdcmac::jacobian(arm, q), to_mat2(entries[i]["J"]), kRefRel, kRefAbs);
    check_close(fdcmac::jacobian_dot(arm, q, dq), to_mat2(entries[i]["Jdot"]), kRefRel, kRefAbs);
  }
}

TEST_CASE("Inverse kinematics matches the ik entries of reference_values.json", "[kinematics]") {
  const ArmParams arm;
  const Json& entries = reference_values()["ik"];
  REQUIRE(entries.size() >= 5);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Vec2 p = to_vec2(entries[i]["x"]);
    CAPTURE(i, fmt::format("p = ({}, {})", p(0), p(1)));
    check_close(fdcmac::inverse_kinematics(arm, p), to_vec2(entries[i]["q"]), kRefRel, kRefAbs);
  }
}

TEST_CASE("Inverse kinematics inverts forward kinematics on the branch", "[kinematics]") {
  // Grid strictly inside q1 ∈ (0, π), q2 ∈ (−π, 0), at least 0.05 rad from the stretched and
  // folded singularities where acos loses precision like ε/|sin q2|. Measured max error:
  // 7.9e-15 rad (default arm), 1.1e-14 rad (unequal links); bound 1e-13.
  for (const ArmParams& arm : {ArmParams{}, ArmParams{0.6, 0.6, 0.7, 1.3}}) {
    for (int i = 0; i <= 20; ++i) {
      for (int j = 0; j <= 20; ++j) {
        const Vec2 q(0.05 + (kPi - 0.1) * i / 20.0, -kPi + 0.05 + (kPi - 0.1) * j / 20.0);
        const Vec2 p = fdcmac::forward_kinematics(arm, q);
        CAPTURE(arm.l1, arm.l2, fmt::format("q = ({}, {}), p = ({}, {})", q(0), q(1), p(0), p(1)));
        const Vec2 back = fdcmac::inverse_kinematics(arm, p);
        const double err = (back - q).cwiseAbs().maxCoeff();
        CHECK(err < 1e-13);
      }
    }
  }
}

TEST_CASE("Jacobian matches central differences of forward kinematics", "[kinematics]") {
  // h = 1e-6: truncation h²/6 |p'''| ≈ 3e-13, rounding ε |p| / h ≈ 4e-10. Measured max error
  // 1.9e-10 over these points; bound 2e-9.
  const ArmParams arm{0.6, 0.6, 0.8, 1.1};
  constexpr double h = 1e-6;
  for (const Vec2& q : {Vec2(0.3, -2.5), Vec2(2.5, -1.85), Vec2(1.0, -1.0), Vec2(-0.7, 0.4)}) {
    Mat2 fd;
    for (int k = 0; k < 2; ++k) {
      const Vec2 e = h * Vec2::Unit(k);
      fd.col(k) = (fdcmac::forward_kinematics(arm, q + e) - fdcmac::forward_kinematics(arm, q - e)) /
                  (2.0 * h);
    }
    CAPTURE(fmt::format("q = ({}, {})", q(0), q(1)));
    const double err = (fdcmac::jacobian(arm, q) - fd).cwiseAbs().maxCoeff();
    CHECK(err < 2e-9);
  }
}

TEST_CASE("Jacobian derivative matches central differences of J along qdot", "[kinematics]") {
  // J̇ = d/dh J(q + h q̇) at h = 0, differenced with h = 1e-6 (same error budget as above,
  // scaled by |q̇| ≤ 2.5). Measured max error 2.0e-10; bound 2e-9.
  const ArmParams arm{0.6, 0.6, 0.8, 1.1};
  constexpr double h = 1e-6;
  for (const Vec2& q : {Vec2(0.3, -2.5), Vec2(2.5, -1.85), Vec2(-0.7, 0.4)}) {
    for (const Vec2& dq : {Vec2(0.5, -0.3), Vec2(-2.0, 2.5)}) {
      const Mat2 fd =
          (fdcmac::jacobian(arm, q + h * dq) - fdcmac::jacobian(arm, q - h * dq)) / (2.0 * h);
      CAPTURE(fmt::format("q = ({}, {}), dq = ({}, {})", q(0), q(1), dq(0), dq(1)));
      const double err = (fdcmac::jacobian_dot(arm, q, dq) - fd).cwiseAbs().maxCoeff();
      CHECK(err < 2e-9);
    }
  }
}

TEST_CASE("Inverse kinematics rejects unreachable and off-branch points", "[kinematics]") {
  const ArmParams arm;
  // Beyond L1 + L2 = 2 m; and, for unequal links, inside |L1 − L2|.
  CHECK_THROWS_AS(fdcmac::inverse_kinematics(arm, Vec2(2.5, 0.3)), std::domain_error);
  CHECK_THROWS_WITH(fdcmac::inverse_kinematics(arm, Vec2(2.5, 0.3)),
                    Contains("(2.5, 0.3)") && Contains("out of reach"));
  CHECK_THROWS_WITH(fdcmac::inverse_kinematics(ArmParams{0.6, 0.6, 1.0, 0.5}, Vec2(0.1, 0.2)),
                    Contains("out of reach"));
  CHECK_THROWS_WITH(fdcmac::inverse_kinematics(arm, Vec2(std::nan(""), 1.0)),
                    Contains("out of reach"));
  // Below the x axis the branch would need q1 < 0.
  CHECK_THROWS_AS(fdcmac::inverse_kinematics(arm, Vec2(0.0, -1.2)), std::domain_error);
  CHECK_THROWS_WITH(fdcmac::inverse_kinematics(arm, Vec2(0.0, -1.2)),
                    Contains("(0, -1.2)") && Contains("branch"));
  // The centre of the default square is on the branch (control: the throws above are not
  // thrown for every point).
  CHECK_NOTHROW(fdcmac::inverse_kinematics(arm, Vec2(0.0, 1.2)));
}

TEST_CASE("Forward kinematics by the angle-sum identities equals the direct form within 4 ulp", "[kinematics]") {
  // p from c12 = c1 c2 − s1 s2 and s12 = s1 c2 + c1 s2 against L1 c1 + L2 cos(q1 + q2) with the
  // sum's own cos and sin, over a grid of both joints' full turn and unequal lengths; and exact
  // points: stretched along x, folded back, at a right angle (p = (L1, L2)).
  ArmParams arm;
  arm.l1 = 0.7;
  arm.l2 = 1.3;
  const double eps = std::numeric_limits<double>::epsilon();
  for (int i = -20; i <= 20; ++i) {
    for (int j = -20; j <= 20; ++j) {
      const Vec2 q(0.157 * i, 0.161 * j);
      const fdcmac::SinCos t2{std::sin(q(1)), std::cos(q(1))};
      const Vec2 direct = fdcmac::forward_kinematics(arm, q);
      const Vec2 sum = fdcmac::forward_kinematics(arm, q, t2);
      CAPTURE(q(0), q(1));
      CHECK(std::abs(sum(0) - direct(0)) <= 4.0 * eps * (arm.l1 + arm.l2));
      CHECK(std::abs(sum(1) - direct(1)) <= 4.0 * eps * (arm.l1 + arm.l2));
    }
  }
  const auto at = [&arm](double q1, double q2) {
    return fdcmac::forward_kinematics(arm, Vec2(q1, q2), fdcmac::SinCos{std::sin(q2), std::cos(q2)});
  };
  CHECK_THAT(at(0.0, 0.0).x(), Catch::Matchers::WithinAbs(2.0, 1e-15));
  CHECK(at(0.0, 0.0).y() == 0.0);
  CHECK_THAT(at(0.0, kPi).x(), Catch::Matchers::WithinAbs(-0.6, 1e-15));
  CHECK_THAT(at(kPi / 2, -kPi / 2).x(), Catch::Matchers::WithinAbs(1.3, 1e-15));
  CHECK_THAT(at(kPi / 2, -kPi / 2).y(), Catch::Matchers::WithinAbs(0.7, 1e-15));
}
