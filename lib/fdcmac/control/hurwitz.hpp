// Eigenvalues of a real square matrix and the Hurwitz test of the error dynamics (SPEC §4, [E1]).
//
// The one eigenvalue computation of the library: the controller config's gain check and the
// Lyapunov solver both ask it. Written out (hurwitz.cpp) instead of Eigen's EigenSolver, whose
// templates were the two most expensive translation units of the build for a check run once
// per experiment.
#pragma once

#include <complex>

#include <Eigen/Core>

namespace fdcmac {

// The eigenvalue λ of A with the largest real part; of a complex pair (A is real) the one with
// Im λ ≥ 0. Throws std::invalid_argument if A is empty, not square or has a non-finite entry,
// std::runtime_error if the iteration does not converge (60 steps for one eigenvalue).
//
// Algorithm: Householder reduction to upper Hessenberg form H = Qᴴ A Q, then shifted QR steps
// H − μI = QR, H ← RQ + μI in complex arithmetic (Givens rotations, Wilkinson shift), splitting
// H where a subdiagonal entry falls below ε (|h(k−1,k−1)| + |h(k,k)|); a 2×2 block [[a, b], [c, d]]
// gives (a + d)/2 ± √(((a − d)/2)² + b c). Cost O(n³). Exact for a triangular A (no step runs).
std::complex<double> rightmost_eigenvalue(const Eigen::MatrixXd& A);

// True iff A is Hurwitz: square, non-empty, finite and Re λ < 0 for every eigenvalue λ.
bool is_hurwitz(const Eigen::MatrixXd& A);

}  // namespace fdcmac
