// Lyapunov matrix P: continuous Lyapunov solver and the error-dynamics matrices (SPEC §4, [E1]).
#include "fdcmac/control/lyapunov.hpp"

#include <complex>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <fmt/format.h>

#include "fdcmac/control/hurwitz.hpp"

namespace fdcmac {

Eigen::MatrixXd solve_continuous_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q) {
  if (A.rows() == 0 || A.rows() != A.cols()) {
    throw std::invalid_argument(fmt::format(
        "solve_continuous_lyapunov: A must be square and non-empty, got {}x{}", A.rows(), A.cols()));
  }
  if (Q.rows() != A.rows() || Q.cols() != A.cols()) {
    throw std::invalid_argument(fmt::format(
        "solve_continuous_lyapunov: Q must be {}x{} like A, got {}x{}", A.rows(), A.cols(),
        Q.rows(), Q.cols()));
  }
  if (!A.allFinite() || !Q.allFinite()) {
    throw std::invalid_argument("solve_continuous_lyapunov: A and Q must have finite entries");
  }
  const double q_norm = Q.norm();
  const double asym = (Q - Q.transpose()).norm();
  if (asym > 1e-10 * q_norm) {
    throw std::invalid_argument(fmt::format(
        "solve_continuous_lyapunov: Q must be symmetric, got ||Q - Q^T||_F = {} (||Q||_F = {})",
        asym, q_norm));
  }
  // Cholesky of the symmetric part succeeds iff it is positive definite.
  const Eigen::LLT<Eigen::MatrixXd> q_llt(0.5 * (Q + Q.transpose()));
  if (q_llt.info() != Eigen::Success) {
    throw std::invalid_argument("solve_continuous_lyapunov: Q must be positive definite");
  }

  const std::complex<double> worst = rightmost_eigenvalue(A);
  if (!(worst.real() < 0.0)) {
    throw std::domain_error(fmt::format(
        "solve_continuous_lyapunov: A is not Hurwitz: eigenvalue {} + {}i has real part >= 0 "
        "(with the printed thesis A = [[0, I], [G1, G2]] this is expected; see [E1])",
        worst.real(), worst.imag()));
  }

  // Column-major vec: vec(Aᵀ P) = (I ⊗ Aᵀ) vec(P), vec(P A) = (Aᵀ ⊗ I) vec(P).
  const Eigen::Index n = A.rows();
  Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n * n, n * n);
  for (Eigen::Index j = 0; j < n; ++j) {
    for (Eigen::Index i = 0; i < n; ++i) {
      const Eigen::Index row = i + n * j;  // entry (i, j) of the equation
      for (Eigen::Index k = 0; k < n; ++k) {
        K(row, k + n * j) += A(k, i);  // (Aᵀ P)(i, j) = Σk A(k, i) P(k, j)
        K(row, i + n * k) += A(k, j);  // (P A)(i, j)  = Σk P(i, k) A(k, j)
      }
    }
  }
  const Eigen::VectorXd rhs = -Eigen::Map<const Eigen::VectorXd>(Q.data(), n * n);
  const Eigen::VectorXd vec_p = K.fullPivLu().solve(rhs);
  Eigen::MatrixXd P = Eigen::Map<const Eigen::MatrixXd>(vec_p.data(), n, n);
  P = (0.5 * (P + P.transpose())).eval();

  const double residual = (A.transpose() * P + P * A + Q).norm();
  const double bound = 1e-8 * (2.0 * A.norm() * P.norm() + q_norm);
  if (!(residual <= bound)) {
    throw std::runtime_error(fmt::format(
        "solve_continuous_lyapunov: residual ||A^T P + P A + Q||_F = {} exceeds the bound {} "
        "= 1e-8 (2 ||A||_F ||P||_F + ||Q||_F); the system is numerically singular",
        residual, bound));
  }
  if (Eigen::LLT<Eigen::MatrixXd>(P).info() != Eigen::Success) {
    throw std::runtime_error(
        "solve_continuous_lyapunov: computed P is not numerically positive definite");
  }
  return P;
}

Eigen::MatrixXd error_dynamics_matrix(const Eigen::MatrixXd& G1, const Eigen::MatrixXd& G2) {
  const Eigen::Index n = G1.rows();
  if (n == 0 || G1.cols() != n || G2.rows() != n || G2.cols() != n) {
    throw std::invalid_argument(fmt::format("error_dynamics_matrix: G1 and G2 must be n×n of one n, got {}x{} and {}x{}",
                                            G1.rows(), G1.cols(), G2.rows(), G2.cols()));
  }
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(2 * n, 2 * n);
  a.topRightCorner(n, n).setIdentity();  // ė1 = e2
  a.bottomLeftCorner(n, n) = -G1;        // ė2 = −G1 e1 − G2 e2  [E1]
  a.bottomRightCorner(n, n) = -G2;
  return a;
}

Eigen::MatrixXd error_input_matrix(int joints) {
  if (joints < 1) throw std::invalid_argument(fmt::format("error_input_matrix: joints must be >= 1, got {}", joints));
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(2 * joints, joints);
  b.bottomRows(joints).setIdentity();
  return b;
}

Eigen::Matrix<double, 4, 2> error_input_matrix() { return error_input_matrix(2); }

}  // namespace fdcmac
