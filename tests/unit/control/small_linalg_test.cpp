// The per-model small linear algebra (control/small_linalg.hpp): the two-link closed forms and
// the chain factorisations, each against values known in closed form, and the two forms against
// each other on the same matrices.
#include "fdcmac/control/small_linalg.hpp"

#include <cmath>
#include <random>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "fdcmac/model/two_link_dynamics.hpp"

using namespace fdcmac;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("small linalg: the symmetric matrix of an upper triangle", "[small_linalg]") {
  CHECK(upper_triangle_size(7) == 28);  // the index itself: forward_cmac_test
  const double upper[6] = {1, 2, 3, 4, 5, 6};
  const MatJ s = symmetric_from_upper(upper, 3);
  MatX expected_s(3, 3);
  expected_s << 1, 2, 3, 2, 4, 5, 3, 5, 6;
  CHECK(MatX(s) == expected_s);
}

TEMPLATE_TEST_CASE("small linalg: spd_solve, least eigenvalue and |det| of [[2, 1], [1, 2]]", "[small_linalg]", Vec2, VecJ) {
  // Eigenvalues 1 and 3, det 3, inverse [[2, −1], [−1, 2]]/3.
  const double upper[3] = {2.0, 1.0, 2.0};
  TestType b(2);
  b << 3.0, 0.0;
  const TestType x = spd_solve(upper, b);
  CHECK_THAT(x(0), WithinRel(2.0, 1e-15));
  CHECK_THAT(x(1), WithinRel(-1.0, 1e-15));
  CHECK(min_eigenvalue_at_least<TestType>(upper, 2, 0.999));
  CHECK_FALSE(min_eigenvalue_at_least<TestType>(upper, 2, 1.001));
  CHECK_THAT(abs_det<TestType>(upper, 2), WithinRel(3.0, 1e-15));
  const double indefinite[3] = {1.0, 2.0, 1.0};  // eigenvalues −1, 3; det −3
  CHECK_FALSE(min_eigenvalue_at_least<TestType>(indefinite, 2, 1e-2));
  CHECK_THAT(abs_det<TestType>(indefinite, 2), WithinRel(3.0, 1e-15));
  const double nan[3] = {std::nan(""), 0.0, 1.0};
  CHECK_FALSE(min_eigenvalue_at_least<TestType>(nan, 2, 1e-2));
}

TEST_CASE("small linalg: the closed forms equal the factorisations on random 2×2 SPD matrices", "[small_linalg]") {
  // a, c > |b|: SPD. The two forms agree to rounding (not bit for bit: adjugate vs LDLᵀ).
  for (int k = 0; k < 50; ++k) {
    const double b = std::sin(1.3 * k), a = std::abs(b) + 0.1 + 0.07 * k, c = std::abs(b) + 0.2 + 0.03 * k;
    const double upper[3] = {a, b, c};
    const Vec2 v(std::cos(0.7 * k), std::sin(0.4 * k) + 0.5);
    const Vec2 x2 = spd_solve(upper, v);
    const VecJ xj = spd_solve(upper, VecJ(v));
    CHECK_THAT(x2(0), WithinAbs(xj(0), 1e-12 * (1.0 + std::abs(xj(0)))));
    CHECK_THAT(x2(1), WithinAbs(xj(1), 1e-12 * (1.0 + std::abs(xj(1)))));
    CHECK_THAT(abs_det<Vec2>(upper, 2), WithinRel(abs_det<VecJ>(upper, 2), 1e-12));
    const double lambda = symmetric_2x2_min_eigenvalue(a, b, c);
    // The least eigenvalue is λ: at λ·(1 − 1e-9) both accept, at λ·(1 + 1e-9) both refuse.
    for (double f : {1.0 - 1e-9, 1.0 + 1e-9}) {
      const bool expected = f < 1.0;
      CHECK(min_eigenvalue_at_least<Vec2>(upper, 2, lambda * f) == expected);
      CHECK(min_eigenvalue_at_least<VecJ>(upper, 2, lambda * f) == expected);
    }
  }
}

TEST_CASE("small linalg: three joints by hand", "[small_linalg]") {
  // S = [[4, 1, 0], [1, 3, 0], [0, 0, 2]]: det 22, eigenvalues (7 ± √5)/2 ≈ 2.38, 4.62 and 2;
  // with the last diagonal entry 3 instead of 2 the least is (7 − √5)/2.
  const double upper[6] = {4, 1, 0, 3, 0, 2};
  VecJ b(3);
  b << 5, 4, 2;  // S·(1, 1, 1)
  const VecJ x = spd_solve(upper, b);
  for (int i = 0; i < 3; ++i) CHECK_THAT(x(i), WithinAbs(1.0, 1e-14));
  CHECK_THAT(abs_det<VecJ>(upper, 3), WithinRel(22.0, 1e-14));
  CHECK(min_eigenvalue_at_least<VecJ>(upper, 3, 2.0 - 1e-9));
  CHECK_FALSE(min_eigenvalue_at_least<VecJ>(upper, 3, 2.0 + 1e-9));
  const double coupled[6] = {4, 1, 0, 3, 0, 3};
  const double lambda = (7.0 - std::sqrt(5.0)) / 2.0;
  CHECK(min_eigenvalue_at_least<VecJ>(coupled, 3, lambda - 1e-9));
  CHECK_FALSE(min_eigenvalue_at_least<VecJ>(coupled, 3, lambda + 1e-9));
}

TEST_CASE("small linalg: the model's M⁻¹ and bias on both model types", "[small_linalg]") {
  // Arm's adjugate and the chain's LLᵀ solve give the same M⁻¹ (to rounding) and the same bias,
  // and M⁻¹ inverts M.
  const ArmParams params{};
  const Arm arm(params);
  const TwoLinkDynamics chain(params);
  const Vec2 q(0.4, -1.1), dq(0.2, -0.3);
  const Mat2 m2 = model_inverse_mass_matrix(arm, q);
  const MatJ mj = model_inverse_mass_matrix(chain, VecX(q));
  CHECK((m2 * arm.mass_matrix(q) - Mat2::Identity()).norm() < 1e-14);
  for (int i = 0; i < 2; ++i) {
    for (int j = 0; j < 2; ++j) CHECK_THAT(mj(i, j), WithinAbs(m2(i, j), 1e-13));
  }
  const Vec2 b2 = model_bias(arm, q, dq);
  const VecJ bj = model_bias(chain, VecX(q), VecX(dq));
  CHECK_THAT(bj(0), WithinAbs(b2(0), 1e-13));
  CHECK_THAT(bj(1), WithinAbs(b2(1), 1e-13));
}

TEST_CASE("small linalg: six joints against Eigen's eigenvalues and solves", "[small_linalg]") {
  // Random symmetric S = A Aᵀ + μ I (SPD) and S − 2 I (indefinite for small μ): spd_solve's x
  // satisfies S x = b to rounding; the least eigenvalue from SelfAdjointEigenSolver decides
  // min_eigenvalue_at_least just below and just above it.
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const int n = 6;
  for (int k = 0; k < 40; ++k) {
    MatX a(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) a(i, j) = u(gen);
    }
    const double mu = 0.05 + 0.02 * k;
    for (const double shift : {0.0, -2.0}) {
      const MatX s = a * a.transpose() + (mu + shift) * MatX::Identity(n, n);
      double upper[upper_triangle_size(6)];
      for (int i = 0; i < n; ++i) {
        for (int j = i; j < n; ++j) upper[upper_triangle_index(i, j, n)] = s(i, j);
      }
      VecJ b(n);
      for (int i = 0; i < n; ++i) b(i) = u(gen);
      const VecJ x = spd_solve(upper, b);
      const Eigen::VectorXd ev = Eigen::SelfAdjointEigenSolver<MatX>(s).eigenvalues();
      const double cond = ev.cwiseAbs().maxCoeff() / ev.cwiseAbs().minCoeff();
      CHECK((s * VecX(x) - VecX(b)).norm() <= 1e-13 * cond * (1.0 + b.norm()));
      const double lambda = ev.minCoeff();
      CHECK(min_eigenvalue_at_least<VecJ>(upper, n, lambda - 1e-9 * (1.0 + std::abs(lambda))));
      CHECK_FALSE(min_eigenvalue_at_least<VecJ>(upper, n, lambda + 1e-9 * (1.0 + std::abs(lambda))));
    }
  }
}

TEST_CASE("small linalg: times, A x on a chain's fixed-capacity types, exactly in integers", "[small_linalg]") {
  // Integer entries: every product and sum is exact, so y is the hand-computed one exactly (a
  // 2×3 matrix, as the law's (PB)ᵀ z is n × 2n, and a square one).
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kSmallMaxJoints, 2 * kSmallMaxJoints> a(2, 3);
  a << 1, 2, 3, -4, 5, -6;
  Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 2 * kSmallMaxJoints, 1> x(3);
  x << 7, -8, 9;
  const auto y = times(a, x);
  REQUIRE(y.size() == 2);
  CHECK(y(0) == 1 * 7 - 2 * 8 + 3 * 9);
  CHECK(y(1) == -4 * 7 - 5 * 8 - 6 * 9);
  MatJ g(3, 3);
  g << 2, 0, 1, 0, 3, 0, -1, 0, 4;
  VecJ e(3);
  e << 1, 2, 3;
  const VecJ ge = times(g, e);
  REQUIRE(ge.size() == 3);
  CHECK(ge(0) == 5.0);
  CHECK(ge(1) == 6.0);
  CHECK(ge(2) == 11.0);
}

TEST_CASE("small linalg: the LDLt solve and the Cholesky test at every compile-time size give the loops' bits", "[small_linalg]") {
  // spd_solve and min_eigenvalue_at_least run the kernel at N = n (unrolled, model/static_size.hpp);
  // N = 0 is the same kernel reading n at run time. Same operations in the same order: == , and
  // the solve still satisfies S x = b (S = A Aᵀ + I, random).
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int n = 1; n <= kSmallMaxJoints; ++n) {
    for (int k = 0; k < 5; ++k) {
      MatX a(n, n);
      for (int i = 0; i < n; ++i) {
        for (int j = 0; j < n; ++j) a(i, j) = u(gen);
      }
      const MatX s = a * a.transpose() + MatX::Identity(n, n);
      double upper[upper_triangle_size(kSmallMaxJoints)];
      for (int i = 0; i < n; ++i) {
        for (int j = i; j < n; ++j) upper[upper_triangle_index(i, j, n)] = s(i, j);
      }
      VecJ b(n);
      for (int i = 0; i < n; ++i) b(i) = u(gen);
      const VecJ x = spd_solve(upper, b);
      const VecJ x_loop = small_linalg_detail::ldlt_solve<0>(upper, b);
      for (int i = 0; i < n; ++i) CHECK(x(i) == x_loop(i));
      CHECK((s * VecX(x) - VecX(b)).norm() <= 1e-12 * (1.0 + b.norm()));
      const double lambda = Eigen::SelfAdjointEigenSolver<MatX>(s).eigenvalues().minCoeff();
      for (const double floor : {lambda - 1e-9, lambda + 1e-9}) {
        CHECK(min_eigenvalue_at_least<VecJ>(upper, n, floor) == small_linalg_detail::cholesky_exists<0>(upper, n, floor));
        CHECK(min_eigenvalue_at_least<VecJ>(upper, n, floor) == (floor < lambda));
      }
    }
  }
}

TEST_CASE("small linalg: times at every compile-time size, n × n and n × 2n, exactly in integers", "[small_linalg]") {
  // times runs at R = n rows and C = n or 2n columns unrolled (model/static_size.hpp): integer
  // entries make every product and sum exact, so y equals the integer sum exactly.
  std::mt19937 gen(5);
  std::uniform_int_distribution<int> u(-9, 9);
  for (int n = 1; n <= kSmallMaxJoints; ++n) {
    for (const int cols : {n, 2 * n}) {
      Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kSmallMaxJoints, 2 * kSmallMaxJoints> a(n, cols);
      Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 2 * kSmallMaxJoints, 1> x(cols);
      for (int j = 0; j < cols; ++j) {
        x(j) = u(gen);
        for (int i = 0; i < n; ++i) a(i, j) = u(gen);
      }
      const auto y = times(a, x);
      REQUIRE(y.size() == n);
      for (int i = 0; i < n; ++i) {
        long long sum = 0;
        for (int j = 0; j < cols; ++j) sum += static_cast<long long>(a(i, j)) * static_cast<long long>(x(j));
        CHECK(y(i) == static_cast<double>(sum));
      }
    }
  }
}
