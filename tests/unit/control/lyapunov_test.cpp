// Tests for the Lyapunov solver and error-dynamics matrices (lib/fdcmac/experiment/lyapunov.hpp): the
// reference P, the residual and structure of P for random Hurwitz A, and the error cases.
#include "fdcmac/control/lyapunov.hpp"

#include <limits>
#include <random>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "reference_data.hpp"

using Catch::Matchers::Contains;
using fdcmac::Mat2;
using fdcmac::Mat4;
using fdcmac::Json;
using fdcmac::test::check_close;
using fdcmac::test::reference_values;
using fdcmac::test::to_mat2;
using fdcmac::test::to_matrix;

TEST_CASE("Lyapunov P matches the lyapunov entries of reference_values.json", "[lyapunov]") {
  const Json& entries = reference_values()["lyapunov"];
  REQUIRE(entries.size() >= 2);
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const Json& e = entries[i];
    CAPTURE(i);
    const Mat4 a = fdcmac::error_dynamics_matrix(to_mat2(e["G1"]), to_mat2(e["G2"]));
    const Eigen::MatrixXd p = fdcmac::solve_continuous_lyapunov(a, to_matrix(e["Q"]));
    check_close(p, to_matrix(e["P"]), 1e-12, 1e-15);
    check_close(p * fdcmac::error_input_matrix(), to_matrix(e["PB"]), 1e-12, 1e-15);
    const Eigen::VectorXd eig = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(p).eigenvalues();
    check_close(eig, to_matrix(e["eig_P"]), 1e-12, 1e-15);
  }
}

TEST_CASE("Error dynamics matrices have the [E1] block structure", "[lyapunov]") {
  Mat2 g1;
  g1 << 0.5, 0.1, 0.2, 0.7;
  Mat2 g2;
  g2 << 1.5, -0.3, 0.0, 2.0;
  Mat4 expected;
  expected << 0, 0, 1, 0,  //
      0, 0, 0, 1,          //
      -0.5, -0.1, -1.5, 0.3,  //
      -0.2, -0.7, 0.0, -2.0;
  CHECK(fdcmac::error_dynamics_matrix(g1, g2) == expected);
  Eigen::Matrix<double, 4, 2> b;
  b << 0, 0, 0, 0, 1, 0, 0, 1;
  CHECK(fdcmac::error_input_matrix() == b);
  // With G1 = G2 = 0.5 I each joint obeys ë + 0.5 ė + 0.5 e = 0: eigenvalues −0.25 ± i√7/4.
  const Eigen::VectorXcd eig =
      Eigen::EigenSolver<Mat4>(fdcmac::error_dynamics_matrix(0.5 * Mat2::Identity(),
                                                             0.5 * Mat2::Identity()))
          .eigenvalues();
  for (Eigen::Index i = 0; i < 4; ++i) {
    CHECK_THAT(eig(i).real(), Catch::Matchers::WithinAbs(-0.25, 1e-14));
    CHECK_THAT(std::abs(eig(i).imag()), Catch::Matchers::WithinAbs(std::sqrt(7.0) / 4.0, 1e-14));
  }
}

TEST_CASE("Lyapunov P is symmetric positive definite with a rounding-level residual for random "
          "Hurwitz A",
          "[lyapunov]") {
  // A = −(X Xᵀ + I) + (S − Sᵀ): its symmetric part is ≤ −I, so every eigenvalue has real part
  // ≤ −1 (Hurwitz by construction). Q = Y Yᵀ + I > 0. Sizes 1..8, 40 draws each, fixed seed.
  // Measured max ‖AᵀP + PA + Q‖_F / (ε ‖Q‖_F) over these 320 draws: 3.9; bound c = 40.
  constexpr double eps = std::numeric_limits<double>::epsilon();
  constexpr double c = 40.0;
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto random_matrix = [&](Eigen::Index n) {
    Eigen::MatrixXd m(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
      for (Eigen::Index j = 0; j < n; ++j) m(i, j) = u(rng);
    }
    return m;
  };
  for (Eigen::Index n = 1; n <= 8; ++n) {
    for (int draw = 0; draw < 40; ++draw) {
      const Eigen::MatrixXd x = random_matrix(n);
      const Eigen::MatrixXd s = 2.0 * random_matrix(n);
      const Eigen::MatrixXd y = random_matrix(n);
      const Eigen::MatrixXd a = -(x * x.transpose() + Eigen::MatrixXd::Identity(n, n)) +
                                (s - s.transpose());
      const Eigen::MatrixXd q = y * y.transpose() + Eigen::MatrixXd::Identity(n, n);
      CAPTURE(n, draw);
      const Eigen::MatrixXd p = fdcmac::solve_continuous_lyapunov(a, q);
      const double ratio = (a.transpose() * p + p * a + q).norm() / (eps * q.norm());
      CHECK(ratio <= c);
      CHECK(p == p.transpose());
      CHECK(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(p).eigenvalues().minCoeff() > 0.0);
    }
  }
}

TEST_CASE("Lyapunov solver rejects the printed (non-Hurwitz) thesis A", "[lyapunov]") {
  // Printed A = [[0, I], [G1, G2]] with G1 = G2 = 0.5 I [E1]: λ² − 0.5 λ − 0.5 = 0, λ = 1, −0.5.
  Mat4 printed = Mat4::Zero();
  printed.topRightCorner<2, 2>() = Mat2::Identity();
  printed.bottomLeftCorner<2, 2>() = 0.5 * Mat2::Identity();
  printed.bottomRightCorner<2, 2>() = 0.5 * Mat2::Identity();
  CHECK_THROWS_AS(fdcmac::solve_continuous_lyapunov(printed, Mat4::Identity()), std::domain_error);
  CHECK_THROWS_WITH(fdcmac::solve_continuous_lyapunov(printed, Mat4::Identity()),
                    Contains("not Hurwitz") && Contains("eigenvalue"));
  // The reported eigenvalue is the one with the largest real part (exact for a diagonal A).
  Eigen::Matrix3d diag = Eigen::Vector3d(-1.0, 2.0, 0.5).asDiagonal();
  CHECK_THROWS_WITH(fdcmac::solve_continuous_lyapunov(diag, Eigen::Matrix3d::Identity()),
                    Contains("eigenvalue 2 + 0i"));
  // Marginally stable (pure rotation, eigenvalues ±i) is not Hurwitz either.
  Mat2 rot;
  rot << 0, 1, -1, 0;
  CHECK_THROWS_AS(fdcmac::solve_continuous_lyapunov(rot, Mat2::Identity()), std::domain_error);
}

TEST_CASE("Lyapunov solver rejects malformed inputs", "[lyapunov]") {
  const Mat4 a = fdcmac::error_dynamics_matrix(0.5 * Mat2::Identity(), 0.5 * Mat2::Identity());
  CHECK_THROWS_AS(fdcmac::solve_continuous_lyapunov(a, Eigen::MatrixXd::Identity(3, 3)),
                  std::invalid_argument);
  CHECK_THROWS_AS(fdcmac::solve_continuous_lyapunov(Eigen::MatrixXd::Identity(3, 4),
                                                    Eigen::MatrixXd::Identity(3, 3)),
                  std::invalid_argument);
  CHECK_THROWS_AS(fdcmac::solve_continuous_lyapunov(Eigen::MatrixXd(0, 0), Eigen::MatrixXd(0, 0)),
                  std::invalid_argument);
  Mat4 q_asym = Mat4::Identity();
  q_asym(0, 1) = 0.1;
  CHECK_THROWS_WITH(fdcmac::solve_continuous_lyapunov(a, q_asym), Contains("symmetric"));
  Mat4 q_indef = Mat4::Identity();
  q_indef(2, 2) = -1.0;
  CHECK_THROWS_WITH(fdcmac::solve_continuous_lyapunov(a, q_indef), Contains("positive definite"));
  CHECK_THROWS_AS(fdcmac::solve_continuous_lyapunov(a, Mat4::Zero()), std::invalid_argument);
  Mat4 a_nan = a;
  a_nan(3, 3) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(fdcmac::solve_continuous_lyapunov(a_nan, Mat4::Identity()),
                  std::invalid_argument);
}
