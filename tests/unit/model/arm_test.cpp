// Tests for fdcmac::Arm (lib/fdcmac/model/arm.hpp): reference values, closed forms and the physical
// identities of the manipulator equation (thesis Property 1 and Property 3, eq. 4.1.0.1–3).
#include "fdcmac/model/arm.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>
#include <fmt/format.h>

#include "reference_data.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using fdcmac::Arm;
using fdcmac::kPi;
using fdcmac::ArmParams;
using fdcmac::Mat2;
using fdcmac::Vec2;
using fdcmac::Vec4;
using fdcmac::Json;
using fdcmac::test::check_close;
using fdcmac::test::reference_values;
using fdcmac::test::to_mat2;
using fdcmac::test::to_vec2;

using fdcmac::test::kRefAbs;
using fdcmac::test::kRefRel;

TEST_CASE("Arm matches every dynamics entry of reference_values.json", "[arm]") {
  const Json& entries = reference_values()["dynamics"];
  REQUIRE(entries.size() >= 6);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Json& e = entries[i];
    ArmParams p;
    p.m1 = e["m1"].get<double>();
    p.m2 = e["m2"].get<double>();
    const Arm arm(p);
    const Vec2 q = to_vec2(e["q"]);
    const Vec2 dq = to_vec2(e["qdot"]);
    CAPTURE(i, fmt::format("q = ({}, {}), qdot = ({}, {}), m2 = {}", q(0), q(1), dq(0), dq(1),
                           p.m2));
    check_close(arm.mass_matrix(q), to_mat2(e["M"]), kRefRel, kRefAbs);
    check_close(arm.coriolis_matrix(q, dq), to_mat2(e["F"]), kRefRel, kRefAbs);
    check_close(arm.coriolis_vector(q, dq), to_vec2(e["F_qdot"]), kRefRel, kRefAbs);
    check_close(arm.inverse_mass_matrix(q), to_mat2(e["Minv"]), kRefRel, kRefAbs);
    const Vec2 minus_minv_v = -arm.inverse_mass_matrix(q) * arm.coriolis_matrix(q, dq) * dq;
    check_close(minus_minv_v, to_vec2(e["minus_Minv_F_qdot"]), kRefRel, kRefAbs);
    CHECK_THAT(arm.kinetic_energy(q, dq), WithinRel(e["energy"].get<double>(), kRefRel) ||
                                              WithinAbs(e["energy"].get<double>(), kRefAbs));
    check_close(arm.forward_dynamics(q, dq, Vec2::Zero()), to_vec2(e["qddot_zero_torque"]),
                kRefRel, kRefAbs);
  }
}

TEST_CASE("Arm p1, p2, p3 follow SPEC §1 from the masses and lengths", "[arm]") {
  const ArmParams p{0.7, 1.9, 1.3, 0.8};
  const Arm arm(p);
  CHECK_THAT(arm.p1(), WithinRel((0.7 + 1.9) * 1.3 * 1.3, 1e-15));
  CHECK_THAT(arm.p2(), WithinRel(1.9 * 0.8 * 0.8, 1e-15));
  CHECK_THAT(arm.p3(), WithinRel(1.9 * 1.3 * 0.8, 1e-15));
  CHECK(arm.params().m2 == 1.9);
}

TEST_CASE("Arm mass matrix is symmetric positive definite and inverted exactly", "[arm]") {
  // Property 1 of the thesis. Also a 2.6 kg m2 (the heaviest payload case) and unequal links.
  for (const ArmParams& p : {ArmParams{}, ArmParams{0.6, 2.6, 1.0, 1.0},
                             ArmParams{0.3, 1.1, 0.7, 1.4}}) {
    const Arm arm(p);
    for (int k = 0; k <= 72; ++k) {
      const double q2 = -kPi + 2.0 * kPi * k / 72.0;
      const Vec2 q(0.4, q2);
      CAPTURE(p.m1, p.m2, p.l1, p.l2, fmt::format("{}", q2));
      const Mat2 m = arm.mass_matrix(q);
      CHECK(m(0, 1) == m(1, 0));
      const Eigen::SelfAdjointEigenSolver<Mat2> eig(m);
      CHECK(eig.eigenvalues().minCoeff() > 0.0);
      // det M = p1 p2 − p3² cos² q2 (closed form, SPEC §1 / inverse_mass_matrix comment).
      const double det = arm.p1() * arm.p2() - std::pow(arm.p3() * std::cos(q2), 2);
      CHECK_THAT(m.determinant(), WithinRel(det, 1e-12));
      // M M⁻¹ = I to rounding, which scales with cond(M) (up to 160 for the unequal-link arm
      // near q2 = 0). Measured max |M M⁻¹ − I| / (cond(M) ε) over this grid: 2.5 (worst
      // entry 1.1e-14); bound 25 cond(M) ε.
      const double cond = eig.eigenvalues().maxCoeff() / eig.eigenvalues().minCoeff();
      const Mat2 should_be_identity = m * arm.inverse_mass_matrix(q);
      CHECK((should_be_identity - Mat2::Identity()).cwiseAbs().maxCoeff() <
            25.0 * cond * std::numeric_limits<double>::epsilon());
    }
  }
}

TEST_CASE("Arm: Mdot - 2F is skew-symmetric along a trajectory (ch. 2.1 Property 3)", "[arm]") {
  // Trajectory q(t) = [0.9 + 0.7 sin 1.3t, −1.6 + 1.1 cos 0.8t], with analytic q̇. Ṁ by central
  // differences with step h = 1e-5, which balances truncation h²/6 |M'''| ~ 1e-11 against
  // rounding ε |M| / h ~ 1e-10. Measured max |N + Nᵀ| over the samples: 4.9e-10; bound 5e-9.
  // With the sign of F flipped the same check measures 8.9.
  const Arm arm(ArmParams{0.6, 1.4, 1.0, 0.9});
  auto q_of = [](double t) {
    return Vec2(0.9 + 0.7 * std::sin(1.3 * t), -1.6 + 1.1 * std::cos(0.8 * t));
  };
  auto dq_of = [](double t) {
    return Vec2(0.7 * 1.3 * std::cos(1.3 * t), -1.1 * 0.8 * std::sin(0.8 * t));
  };
  constexpr double h = 1e-5;
  for (int k = 0; k < 50; ++k) {
    const double t = 0.37 * k;
    CAPTURE(t);
    const Mat2 m_dot = (arm.mass_matrix(q_of(t + h)) - arm.mass_matrix(q_of(t - h))) / (2.0 * h);
    const Mat2 n = m_dot - 2.0 * arm.coriolis_matrix(q_of(t), dq_of(t));
    const double sym = (n + n.transpose()).cwiseAbs().maxCoeff();
    CHECK(sym < 5e-9);
  }
}

TEST_CASE("Arm inverse dynamics at zero acceleration equals V", "[arm]") {
  const Arm arm(ArmParams{});
  for (const Vec2& q : {Vec2(0.3, -2.5), Vec2(2.5, -1.85), Vec2(-1.0, 0.7)}) {
    for (const Vec2& dq : {Vec2(0.5, -0.3), Vec2(-2.0, 1.5), Vec2(0.0, 3.0)}) {
      const Vec2 tau = arm.inverse_dynamics(q, dq, Vec2::Zero());
      // V from its definition F q̇ (eq. 4.1.0.3), computed independently of coriolis_vector.
      check_close(tau, arm.coriolis_matrix(q, dq) * dq, 1e-14, 1e-16);
      check_close(arm.coriolis_vector(q, dq), arm.coriolis_matrix(q, dq) * dq, 1e-14, 1e-16);
    }
  }
}

TEST_CASE("Arm inverse dynamics undoes forward dynamics", "[arm]") {
  // cond(M) ≈ 30 here, so τ → q̈ → τ loses a few tens of ulps at most: 1e-13 relative with a
  // 1e-14 absolute floor for the small components.
  const Arm arm(ArmParams{0.6, 1.6, 1.0, 1.0});
  for (const Vec2& q : {Vec2(0.1, -0.2), Vec2(1.7, -1.2), Vec2(2.9, -2.9)}) {
    for (const Vec2& dq : {Vec2(0.4, -0.9), Vec2(-1.5, 2.5)}) {
      for (const Vec2& tau : {Vec2(1.0, -0.5), Vec2(-3.0, 0.02)}) {
        const Vec2 ddq = arm.forward_dynamics(q, dq, tau);
        check_close(arm.inverse_dynamics(q, dq, ddq), tau, 1e-13, 1e-14);
        // The state derivative is the same map in first-order form.
        const Vec4 x(q(0), q(1), dq(0), dq(1));
        const Vec4 dx = arm.state_derivative(x, tau);
        check_close(dx.head<2>(), dq, 0.0, 0.0);
        check_close(dx.tail<2>(), ddq, 1e-15, 1e-16);
      }
    }
  }
}

TEST_CASE("Arm constructor rejects non-positive and non-finite parameters", "[arm]") {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_MATCHES(Arm(ArmParams{0.0, 0.6, 1.0, 1.0}), std::invalid_argument,
                       Catch::Matchers::Message("Arm: ArmParams.m1 must be finite and > 0, got 0"));
  CHECK_THROWS_AS(Arm(ArmParams{0.6, -0.1, 1.0, 1.0}), std::invalid_argument);
  CHECK_THROWS_WITH(Arm(ArmParams{0.6, -0.1, 1.0, 1.0}), Contains("m2"));
  CHECK_THROWS_WITH(Arm(ArmParams{0.6, nan, 1.0, 1.0}), Contains("m2"));
  CHECK_THROWS_WITH(Arm(ArmParams{0.6, 0.6, nan, 1.0}), Contains("l1"));
  CHECK_THROWS_WITH(Arm(ArmParams{0.6, 0.6, 1.0, inf}), Contains("l2"));
  CHECK_THROWS_AS(Arm(ArmParams{0.6, 0.6, 1.0, inf}), std::invalid_argument);
  CHECK_NOTHROW(Arm(ArmParams{}));
}
