// The rightmost eigenvalue and the Hurwitz test (control/hurwitz.hpp): Householder reduction to
// Hessenberg form, then the shifted QR iteration in complex arithmetic.
//
// Written out here rather than taken from Eigen: its EigenSolver/RealSchur templates cost 15–35 CPU
// seconds to compile (Release, sanitizers) for a check run once per experiment on n ≤ 16.
#include "fdcmac/control/hurwitz.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

namespace fdcmac {
namespace {

using Complex = std::complex<double>;

// A dense complex n×n matrix, row-major.
class ComplexSquare {
 public:
  explicit ComplexSquare(const Eigen::MatrixXd& a) : n_(a.rows()), v_(static_cast<std::size_t>(n_ * n_)) {
    for (Eigen::Index i = 0; i < n_; ++i) {
      for (Eigen::Index j = 0; j < n_; ++j) (*this)(i, j) = a(i, j);
    }
  }
  Complex& operator()(Eigen::Index i, Eigen::Index j) { return v_[static_cast<std::size_t>(i * n_ + j)]; }
  Eigen::Index size() const { return n_; }

 private:
  Eigen::Index n_;
  std::vector<Complex> v_;
};

// H ← P H P with the Householder reflector P = I − 2 w wᴴ/(wᴴw) that maps column k below the
// subdiagonal onto its first entry, for k = 0 … n − 3: H becomes upper Hessenberg, similar to A.
// A column already zero below the subdiagonal is left alone, so a triangular A stays exact.
void reduce_to_hessenberg(ComplexSquare& h) {
  const Eigen::Index n = h.size();
  std::vector<Complex> w(static_cast<std::size_t>(n));
  for (Eigen::Index k = 0; k + 2 < n; ++k) {
    double below = 0.0;  // ‖H(k+2:n, k)‖²
    for (Eigen::Index i = k + 2; i < n; ++i) below += std::norm(h(i, k));
    if (below == 0.0) continue;
    const Complex x0 = h(k + 1, k);
    const double norm_x = std::sqrt(below + std::norm(x0));
    // w = x − α e1 with α = −e^{i arg x0} ‖x‖: no cancellation in w's first entry.
    const Complex phase = std::abs(x0) == 0.0 ? Complex(1.0) : x0 / std::abs(x0);
    w[static_cast<std::size_t>(k + 1)] = x0 + phase * norm_x;
    for (Eigen::Index i = k + 2; i < n; ++i) w[static_cast<std::size_t>(i)] = h(i, k);
    double ww = 0.0;
    for (Eigen::Index i = k + 1; i < n; ++i) ww += std::norm(w[static_cast<std::size_t>(i)]);
    // Left: H ← H − (2/wᴴw) w (wᴴ H), rows k+1 … n−1.
    for (Eigen::Index j = 0; j < n; ++j) {
      Complex s = 0.0;
      for (Eigen::Index i = k + 1; i < n; ++i) s += std::conj(w[static_cast<std::size_t>(i)]) * h(i, j);
      s *= 2.0 / ww;
      for (Eigen::Index i = k + 1; i < n; ++i) h(i, j) -= w[static_cast<std::size_t>(i)] * s;
    }
    // Right: H ← H − (2/wᴴw) (H w) wᴴ, columns k+1 … n−1.
    for (Eigen::Index i = 0; i < n; ++i) {
      Complex s = 0.0;
      for (Eigen::Index j = k + 1; j < n; ++j) s += h(i, j) * w[static_cast<std::size_t>(j)];
      s *= 2.0 / ww;
      for (Eigen::Index j = k + 1; j < n; ++j) h(i, j) -= s * std::conj(w[static_cast<std::size_t>(j)]);
    }
    for (Eigen::Index i = k + 2; i < n; ++i) h(i, k) = 0.0;  // zero by construction
  }
}

// The eigenvalues m ± √(((a − d)/2)² + b c), m = (a + d)/2, of [[a, b], [c, d]].
std::pair<Complex, Complex> eigenvalues_2x2(Complex a, Complex b, Complex c, Complex d) {
  const Complex p = 0.5 * (a - d);
  const Complex r = std::sqrt(p * p + b * c);
  const Complex m = 0.5 * (a + d);
  return {m + r, m - r};
}

// Every eigenvalue of the upper Hessenberg H (overwritten): QR steps H − μI = QR, H ← RQ + μI
// by Givens rotations on the active window H(lo:hi, lo:hi), with the Wilkinson shift μ (the
// eigenvalue of the trailing 2×2 block nearer H(hi, hi)); a negligible subdiagonal entry splits
// the window, a 1×1 or 2×2 window gives its eigenvalues directly.
std::vector<Complex> hessenberg_eigenvalues(ComplexSquare& h) {
  const Eigen::Index n = h.size();
  const double eps = std::numeric_limits<double>::epsilon();
  std::vector<Complex> out;
  std::vector<Complex> cs(static_cast<std::size_t>(n)), sn(static_cast<std::size_t>(n));
  Eigen::Index hi = n - 1;
  int iterations = 0;
  while (hi >= 0) {
    // lo: the start of the unreduced block ending at hi.
    Eigen::Index lo = hi;
    while (lo > 0) {
      double scale = std::abs(h(lo - 1, lo - 1)) + std::abs(h(lo, lo));
      if (scale == 0.0) {
        for (Eigen::Index i = 0; i <= hi; ++i) scale += std::abs(h(lo, i)) + std::abs(h(i, lo));
      }
      if (std::abs(h(lo, lo - 1)) <= eps * scale) {
        h(lo, lo - 1) = 0.0;
        break;
      }
      --lo;
    }
    if (lo == hi) {
      out.push_back(h(hi, hi));
      hi -= 1;
      iterations = 0;
      continue;
    }
    if (lo + 1 == hi) {
      const auto [l1, l2] = eigenvalues_2x2(h(lo, lo), h(lo, hi), h(hi, lo), h(hi, hi));
      out.push_back(l1);
      out.push_back(l2);
      hi -= 2;
      iterations = 0;
      continue;
    }
    if (++iterations > 60) throw std::runtime_error("rightmost_eigenvalue: the QR iteration did not converge");
    Complex mu;
    if (iterations % 20 == 0) {
      mu = h(hi, hi) + 0.75 * std::abs(h(hi, hi - 1));  // an exceptional shift breaks a cycle
    } else {
      const auto [l1, l2] = eigenvalues_2x2(h(hi - 1, hi - 1), h(hi - 1, hi), h(hi, hi - 1), h(hi, hi));
      mu = std::abs(l1 - h(hi, hi)) <= std::abs(l2 - h(hi, hi)) ? l1 : l2;
    }
    for (Eigen::Index k = lo; k <= hi; ++k) h(k, k) -= mu;
    // R = Gᴴ(hi−1) … Gᴴ(lo) (H − μI): each rotation zeroes H(k+1, k).
    for (Eigen::Index k = lo; k < hi; ++k) {
      const Complex x = h(k, k), y = h(k + 1, k);
      const double r = std::hypot(std::abs(x), std::abs(y));
      const Complex c = r == 0.0 ? Complex(1.0) : x / r, s = r == 0.0 ? Complex(0.0) : y / r;
      cs[static_cast<std::size_t>(k)] = c;
      sn[static_cast<std::size_t>(k)] = s;
      for (Eigen::Index j = k; j <= hi; ++j) {
        const Complex a = h(k, j), b = h(k + 1, j);
        h(k, j) = std::conj(c) * a + std::conj(s) * b;
        h(k + 1, j) = -s * a + c * b;
      }
    }
    // RQ: the same rotations from the right, columns k and k+1.
    for (Eigen::Index k = lo; k < hi; ++k) {
      const Complex c = cs[static_cast<std::size_t>(k)], s = sn[static_cast<std::size_t>(k)];
      for (Eigen::Index i = lo; i <= std::min(k + 1, hi); ++i) {
        const Complex a = h(i, k), b = h(i, k + 1);
        h(i, k) = a * c + b * s;
        h(i, k + 1) = -a * std::conj(s) + b * std::conj(c);
      }
    }
    for (Eigen::Index k = lo; k <= hi; ++k) h(k, k) += mu;
  }
  return out;
}

}  // namespace

std::complex<double> rightmost_eigenvalue(const Eigen::MatrixXd& A) {
  if (A.rows() == 0 || A.rows() != A.cols()) {
    throw std::invalid_argument(
        fmt::format("rightmost_eigenvalue: A must be square and non-empty, got {}x{}", A.rows(), A.cols()));
  }
  if (!A.allFinite()) throw std::invalid_argument("rightmost_eigenvalue: A must have finite entries");
  ComplexSquare h(A);
  reduce_to_hessenberg(h);
  const std::vector<Complex> eigenvalues = hessenberg_eigenvalues(h);
  Complex best = eigenvalues.front();
  for (const Complex& l : eigenvalues) {
    if (l.real() > best.real()) best = l;
  }
  // A is real, so the conjugate of an eigenvalue is one too: report the one with Im ≥ 0.
  return {best.real(), std::abs(best.imag())};
}

bool is_hurwitz(const Eigen::MatrixXd& A) {
  if (A.rows() == 0 || A.rows() != A.cols() || !A.allFinite()) return false;
  return rightmost_eigenvalue(A).real() < 0.0;
}

}  // namespace fdcmac
