// Lyapunov matrix P of the tracking-error dynamics (SPEC §4; thesis ch. 5.1, 7.2, [E1]).
//
// With z = [e1; e2], e1 = q − qd, e2 = q̇ − q̇d, the nominal closed loop ė2 = −G1 e1 − G2 e2 is
//   ż = A z,   A = [[0, I], [−G1, −G2]]   [E1],   B = [[0], [I]]
// and P = Pᵀ > 0 solves Aᵀ P + P A = −Q (eq. after 5.1.0.7 and 7.2.0.19).
#pragma once

#include <Eigen/Core>

#include "fdcmac/model/types.hpp"

namespace fdcmac {

// Solves the continuous-time Lyapunov equation
//     Aᵀ P + P A = −Q
// for P, with A, Q real n×n. A unique solution exists iff λi(A) + λj(A) ≠ 0 for all i, j; it
// is symmetric positive definite whenever A is Hurwitz (all Re λ < 0) and Q = Qᵀ > 0, which is
// the only case accepted here.
//
// Throws:
//  - std::invalid_argument if A or Q is empty or not square, their sizes differ, an entry is
//    not finite, Q is not symmetric (‖Q − Qᵀ‖_F > 1e-10 ‖Q‖_F) or Q is not positive definite;
//  - std::domain_error if A is not Hurwitz, naming the eigenvalue with the largest real part;
//  - std::runtime_error if the computed P has residual
//        ‖Aᵀ P + P A + Q‖_F > 1e-8 (2 ‖A‖_F ‖P‖_F + ‖Q‖_F)
//    (a guard against a numerically singular system, far above rounding: the tests show the
//    residual is a few ε ‖Q‖), or if P is not numerically positive definite.
//
// The Hurwitz test asks rightmost_eigenvalue (control/hurwitz.hpp).
//
// Algorithm: the Kronecker form (I ⊗ Aᵀ + Aᵀ ⊗ I) vec(P) = −vec(Q), an n²×n² linear system
// solved by full-pivot LU, then P ← (P + Pᵀ)/2 to remove the rounding asymmetry. Cost
// O(n⁶) time and O(n⁴) memory: fine for the n ≤ 8 used here (n = 4: a 16×16 solve, done once
// per run); use Bartels–Stewart (O(n³)) for anything larger.
Eigen::MatrixXd solve_continuous_lyapunov(const Eigen::MatrixXd& A, const Eigen::MatrixXd& Q);

// A = [[0, I], [−G1, −G2]], the error dynamics under the nominal control law.  [E1]
// 2n×2n for G1 and G2 n×n (two joints: the 4×4 of the thesis); throws std::invalid_argument
// when G1, G2 are not square of one size.
Eigen::MatrixXd error_dynamics_matrix(const Eigen::MatrixXd& G1, const Eigen::MatrixXd& G2);

// B = [[0], [I]] (2n×n): the control/learning terms enter the ė2 rows.
Eigen::MatrixXd error_input_matrix(int joints);
Eigen::Matrix<double, 4, 2> error_input_matrix();

}  // namespace fdcmac
