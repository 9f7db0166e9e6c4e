// Tests for the rightmost eigenvalue and the Hurwitz test (lib/fdcmac/control/hurwitz.hpp),
// against closed forms: triangular matrices, rotations, the scalar error dynamics
// λ² + k2 λ + k1 = 0, a companion matrix with known roots and similarity transforms of
// blocks with known eigenvalues.
#include "fdcmac/control/hurwitz.hpp"

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "fdcmac/control/lyapunov.hpp"

using Catch::Matchers::WithinAbs;
using fdcmac::Mat2;
using fdcmac::is_hurwitz;
using fdcmac::rightmost_eigenvalue;

TEST_CASE("rightmost eigenvalue of a triangular matrix is its largest diagonal entry, exactly", "[hurwitz]") {
  Eigen::Matrix3d diag = Eigen::Vector3d(-1.0, 2.0, 0.5).asDiagonal();
  CHECK(rightmost_eigenvalue(diag) == std::complex<double>(2.0, 0.0));
  Eigen::Matrix4d upper;
  upper << -3, 7, 1, 9,  //
      0, -0.5, 4, -2,    //
      0, 0, -8, 5,       //
      0, 0, 0, -1.25;
  CHECK(rightmost_eigenvalue(upper) == std::complex<double>(-0.5, 0.0));
  CHECK(is_hurwitz(upper));
  CHECK_FALSE(is_hurwitz(diag));
  Eigen::MatrixXd one(1, 1);
  one << -1e-300;
  CHECK(is_hurwitz(one));
  one << 0.0;
  CHECK_FALSE(is_hurwitz(one));  // Re λ = 0 is not Hurwitz
}

TEST_CASE("rightmost eigenvalue of a rotation block is alpha + i beta", "[hurwitz]") {
  // [[α, β], [−β, α]] has eigenvalues α ± iβ; the one with Im > 0 is reported.
  for (const double alpha : {-2.0, 0.0, 0.75}) {
    for (const double beta : {0.5, 1.0, 30.0}) {
      CAPTURE(alpha, beta);
      Mat2 r;
      r << alpha, beta, -beta, alpha;
      const std::complex<double> l = rightmost_eigenvalue(r);
      CHECK_THAT(l.real(), WithinAbs(alpha, 1e-14 * (1 + beta)));
      CHECK_THAT(l.imag(), WithinAbs(beta, 1e-14 * (1 + beta)));
      CHECK(is_hurwitz(r) == (alpha < 0.0));
    }
  }
}

TEST_CASE("rightmost eigenvalue of the [E1] error dynamics solves lambda^2 + k2 lambda + k1 = 0", "[hurwitz]") {
  // G1 = k1 I, G2 = k2 I: each joint obeys ë + k2 ė + k1 e = 0.
  struct Case {
    double k1, k2, re, im;
  };
  for (const Case& c : {Case{5.0, 2.0, -1.0, 2.0},                              // −1 ± 2i
                        Case{0.5, 0.5, -0.25, std::sqrt(7.0) / 4.0},            // −0.25 ± i√7/4
                        Case{2.0, 3.0, -1.0, 0.0},                              // −1, −2
                        Case{-1.0, 1.0, (-1.0 + std::sqrt(5.0)) / 2.0, 0.0}}) {  // unstable
    CAPTURE(c.k1, c.k2);
    const Eigen::MatrixXd a = fdcmac::error_dynamics_matrix(c.k1 * Mat2::Identity(), c.k2 * Mat2::Identity());
    const std::complex<double> l = rightmost_eigenvalue(a);
    CHECK_THAT(l.real(), WithinAbs(c.re, 1e-12));
    CHECK_THAT(std::abs(l.imag()), WithinAbs(c.im, 1e-12));
    CHECK(is_hurwitz(a) == (c.re < 0.0));
  }
  // The printed thesis A = [[0, I], [G1, G2]], G1 = G2 = 0.5 I [E1]: λ² − 0.5 λ − 0.5 = 0, λ = 1, −0.5.
  Eigen::Matrix4d printed = Eigen::Matrix4d::Zero();
  printed.topRightCorner<2, 2>() = Mat2::Identity();
  printed.bottomLeftCorner<2, 2>() = 0.5 * Mat2::Identity();
  printed.bottomRightCorner<2, 2>() = 0.5 * Mat2::Identity();
  CHECK_THAT(rightmost_eigenvalue(printed).real(), WithinAbs(1.0, 1e-12));
  CHECK_FALSE(is_hurwitz(printed));
}

TEST_CASE("rightmost eigenvalue of a companion matrix is its polynomial's largest root", "[hurwitz]") {
  // Companion matrix of λ⁴ + c3 λ³ + c2 λ² + c1 λ + c0: ones below the diagonal, last column −c.
  auto companion = [](double c0, double c1, double c2, double c3) {
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    m.bottomLeftCorner<3, 3>().setIdentity();
    m.col(3) << -c0, -c1, -c2, -c3;
    return m;
  };
  // (λ + 1)(λ + 2)(λ + 3) = λ³ + 6 λ² + 11 λ + 6, times (λ − 1/4) and times (λ + 1/4).
  const Eigen::Matrix4d unstable = companion(-1.5, 3.25, 9.5, 5.75);
  CHECK_THAT(rightmost_eigenvalue(unstable).real(), WithinAbs(0.25, 1e-12));
  CHECK_THAT(rightmost_eigenvalue(unstable).imag(), WithinAbs(0.0, 1e-12));
  CHECK_FALSE(is_hurwitz(unstable));
  const Eigen::Matrix4d stable = companion(1.5, 8.75, 12.5, 6.25);
  CHECK_THAT(rightmost_eigenvalue(stable).real(), WithinAbs(-0.25, 1e-12));
  CHECK(is_hurwitz(stable));
}

TEST_CASE("rightmost eigenvalue is invariant under similarity transforms", "[hurwitz]") {
  // D = diag(blocks with known eigenvalues), A = S D S⁻¹ for a well-conditioned random S.
  std::mt19937 rng(20261217);
  std::uniform_real_distribution<double> u(-0.3, 0.3);
  for (int draw = 0; draw < 20; ++draw) {
    CAPTURE(draw);
    Eigen::MatrixXd d = Eigen::MatrixXd::Zero(6, 6);
    const double alpha = -1.0 + 2.0 * (u(rng) + 0.3) / 0.6;  // Re of the complex pair, in [−1, 1]
    d.block<2, 2>(0, 0) << alpha, 2.0, -2.0, alpha;          // α ± 2i
    d(2, 2) = -3.0;
    d(3, 3) = -1.5;
    d.block<2, 2>(4, 4) << -4.0, 0.5, -0.5, -4.0;  // −4 ± 0.5i
    Eigen::MatrixXd s = Eigen::MatrixXd::Identity(6, 6);
    for (Eigen::Index i = 0; i < 6; ++i) {
      for (Eigen::Index j = 0; j < 6; ++j) s(i, j) += u(rng);
    }
    const Eigen::MatrixXd a = s * d * s.inverse();
    const std::complex<double> l = rightmost_eigenvalue(a);
    const double right = std::max(alpha, -1.5);
    CHECK_THAT(l.real(), WithinAbs(right, 1e-9));
    CHECK_THAT(std::abs(l.imag()), WithinAbs(alpha > -1.5 ? 2.0 : 0.0, 1e-9));
    CHECK(is_hurwitz(a) == (right < 0.0));
  }
}

TEST_CASE("rightmost eigenvalue agrees with Eigen's EigenSolver on random 4x4 matrices", "[hurwitz]") {
  // An independent implementation (real Schur form, Francis double shift) as the reference.
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int draw = 0; draw < 200; ++draw) {
    CAPTURE(draw);
    Eigen::Matrix4d a;
    for (Eigen::Index i = 0; i < 4; ++i) {
      for (Eigen::Index j = 0; j < 4; ++j) a(i, j) = g(rng);
    }
    const Eigen::Vector4cd reference = Eigen::EigenSolver<Eigen::Matrix4d>(a, false).eigenvalues();
    Eigen::Index k = 0;
    for (Eigen::Index i = 1; i < 4; ++i) {
      if (reference(i).real() > reference(k).real()) k = i;
    }
    const std::complex<double> l = rightmost_eigenvalue(a);
    CHECK_THAT(l.real(), WithinAbs(reference(k).real(), 1e-10));
    CHECK_THAT(l.imag(), WithinAbs(std::abs(reference(k).imag()), 1e-10));
    CHECK(l.imag() >= 0.0);
  }
}

TEST_CASE("SPD gains make the [E1] error dynamics Hurwitz", "[hurwitz]") {
  // ë + G2 ė + G1 e = 0 with G1, G2 symmetric positive definite: the energy V = ½ėᵀė + ½eᵀG1e
  // has V̇ = −ėᵀG2ė ≤ 0, zero only at rest, so (LaSalle) A is Hurwitz for every draw. With −G1
  // instead, V = ½ėᵀė − ½eᵀG1e still has V̇ ≤ 0 and is < 0 at e = an eigenvector of G1, ė = 0,
  // so that motion never reaches the origin (V = 0 there): not Hurwitz.
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int draw = 0; draw < 30; ++draw) {
    CAPTURE(draw);
    const int n = 1 + draw % 4;
    Eigen::MatrixXd y1(n, n), y2(n, n);
    for (int i = 0; i < n; ++i) {
      for (int j = 0; j < n; ++j) {
        y1(i, j) = g(rng);
        y2(i, j) = g(rng);
      }
    }
    const Eigen::MatrixXd g1 = y1 * y1.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
    const Eigen::MatrixXd g2 = y2 * y2.transpose() + 0.1 * Eigen::MatrixXd::Identity(n, n);
    CHECK(is_hurwitz(fdcmac::error_dynamics_matrix(g1, g2)));
    CHECK_FALSE(is_hurwitz(fdcmac::error_dynamics_matrix(-g1, g2)));
  }
}

TEST_CASE("rightmost eigenvalue rejects empty, non-square and non-finite matrices", "[hurwitz]") {
  CHECK_THROWS_AS(rightmost_eigenvalue(Eigen::MatrixXd(0, 0)), std::invalid_argument);
  CHECK_THROWS_AS(rightmost_eigenvalue(Eigen::MatrixXd::Identity(2, 3)), std::invalid_argument);
  Mat2 bad = -Mat2::Identity();
  bad(0, 1) = std::numeric_limits<double>::quiet_NaN();
  CHECK_THROWS_AS(rightmost_eigenvalue(bad), std::invalid_argument);
  CHECK_FALSE(is_hurwitz(bad));
  bad(0, 1) = std::numeric_limits<double>::infinity();
  CHECK_FALSE(is_hurwitz(bad));
  CHECK_FALSE(is_hurwitz(Eigen::MatrixXd(0, 0)));
  CHECK_FALSE(is_hurwitz(Eigen::MatrixXd::Identity(2, 3)));
}
