// RigidBodyChain (lib/fdcmac/model/rigid_body_chain.hpp): RNE, composite rigid bodies, Cholesky.
#include "fdcmac/model/rigid_body_chain.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace fdcmac {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

Matrix3d skew(const Vector3d& a) {
  Matrix3d s;
  s << 0.0, -a(2), a(1), a(2), 0.0, -a(0), -a(1), a(0), 0.0;
  return s;
}

// Rot(a, θ) = cθ I + sθ [a]× + (1 − cθ) a aᵀ (Rodrigues), a a unit vector.
Matrix3d axis_rotation(const Vector3d& a, double theta) {
  const double c = std::cos(theta), s = std::sin(theta);
  Matrix3d r = ((1.0 - c) * a) * a.transpose();
  r.diagonal().array() += c;
  r += s * skew(a);
  return r;
}

// B (in a child frame placed in its parent by R, r) expressed in the parent frame:
//   h' = R h + m r,  I' = R I Rᵀ − m [r]×² − [r]×[R h]× − [R h]×[r]×   (c' = r + R c).
void add_transformed(const BodyInertia& b, const Matrix3d& R, const Vector3d& r, BodyInertia& into) {
  const Vector3d rh = R * b.h;
  const Matrix3d sr = skew(r), srh = skew(rh);
  into.m += b.m;
  into.h += rh + b.m * r;
  into.I += R * b.I * R.transpose() - b.m * (sr * sr) - sr * srh - srh * sr;
}

}  // namespace

RigidBodyChain::RigidBodyChain(std::vector<ChainBody> bodies, const Eigen::Isometry3d& tool, const Eigen::Vector3d& gravity)
    : bodies_(std::move(bodies)), tool_(tool), gravity_(gravity) {
  if (bodies_.empty()) throw std::invalid_argument("RigidBodyChain: no bodies");
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    if (!(std::abs(bodies_[i].axis.norm() - 1.0) < 1e-12)) {
      throw std::invalid_argument(fmt::format("RigidBodyChain: the axis of joint {} is not a unit vector", i + 1));
    }
  }
  const std::size_t n = bodies_.size();
  R_.resize(n);
  p_.resize(n);
  w_.resize(n);
  v_.resize(n);
  dw_.resize(n);
  dv_.resize(n);
  n_.resize(n);
  f_.resize(n);
  composite_.resize(n);
  m_.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  rhs_.resize(static_cast<Eigen::Index>(n));
  llt_ = Eigen::LLT<Eigen::MatrixXd>(static_cast<Eigen::Index>(n));
}

void RigidBodyChain::place(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    const ChainBody& b = bodies_[i];
    const double qi = q(static_cast<Eigen::Index>(i));
    if (b.prismatic) {
      R_[i] = b.R0;
      p_[i] = b.p0 + b.R0 * (b.axis * qi);
    } else {
      R_[i] = b.R0 * axis_rotation(b.axis, qi);
      p_[i] = b.p0;
    }
  }
}

void RigidBodyChain::bias(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& dq,
                          Eigen::Ref<Eigen::VectorXd> out) const {
  place(q);
  placed_bias(dq, out);
}

void RigidBodyChain::placed_bias(const Eigen::Ref<const Eigen::VectorXd>& dq, Eigen::Ref<Eigen::VectorXd> out) const {
  const std::size_t n = bodies_.size();
  // Base: at rest, spatial acceleration [0; −g] (gravity as an upward acceleration of the base).
  Vector3d w = Vector3d::Zero(), v = Vector3d::Zero(), dw = Vector3d::Zero(), dv = -gravity_;
  for (std::size_t i = 0; i < n; ++i) {
    const ChainBody& b = bodies_[i];
    const Matrix3d Et = R_[i].transpose();  // parent → body coordinates
    const Vector3d& r = p_[i];
    const Vector3d u = b.axis * dq(static_cast<Eigen::Index>(i));
    Vector3d wi = Et * w, vi = Et * (v + w.cross(r));
    Vector3d dwi = Et * dw, dvi = Et * (dv + dw.cross(r));
    if (b.prismatic) {
      vi += u;
      dvi += wi.cross(u);  // V ×m [0; u] = [0; ω × u]
    } else {
      wi += u;
      dwi += wi.cross(u);  // V ×m [u; 0] = [ω × u; v × u]
      dvi += vi.cross(u);
    }
    // F = I A + V ×f (I V), I·[ω; v] = [I_o ω + h × v; m v − h × ω], V ×f [n; f] = [ω × n + v × f; ω × f].
    const BodyInertia& I = b.inertia;
    const Vector3d iw = I.I * wi + I.h.cross(vi), iv = I.m * vi - I.h.cross(wi);
    n_[i] = I.I * dwi + I.h.cross(dvi) + wi.cross(iw) + vi.cross(iv);
    f_[i] = I.m * dvi - I.h.cross(dwi) + wi.cross(iv);
    w = wi;
    v = vi;
    dw = dwi;
    dv = dvi;
  }
  for (std::size_t i = n; i-- > 0;) {
    const ChainBody& b = bodies_[i];
    out(static_cast<Eigen::Index>(i)) = b.prismatic ? b.axis.dot(f_[i]) : b.axis.dot(n_[i]);
    if (i > 0) {  // F_{i−1} += X_iᵀ F_i: f' = R f, n' = R n + p × f'
      const Vector3d fp = R_[i] * f_[i];
      f_[i - 1] += fp;
      n_[i - 1] += R_[i] * n_[i] + p_[i].cross(fp);
    }
  }
}

void RigidBodyChain::mass_matrix(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::MatrixXd> m) const {
  place(q);
  placed_mass_matrix(m);
}

void RigidBodyChain::placed_mass_matrix(Eigen::Ref<Eigen::MatrixXd> m) const {
  const std::size_t n = bodies_.size();
  for (std::size_t i = n; i-- > 0;) {
    composite_[i] = bodies_[i].inertia;
    if (i + 1 < n) add_transformed(composite_[i + 1], R_[i + 1], p_[i + 1], composite_[i]);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const ChainBody& b = bodies_[i];
    const BodyInertia& c = composite_[i];
    // F = Ic S: revolute S = [a; 0] → [I a; −h × a]; prismatic S = [0; a] → [h × a; m a].
    Vector3d fn = b.prismatic ? Vector3d(c.h.cross(b.axis)) : Vector3d(c.I * b.axis);
    Vector3d ff = b.prismatic ? Vector3d(c.m * b.axis) : Vector3d(-c.h.cross(b.axis));
    const auto col = static_cast<Eigen::Index>(i);
    m(col, col) = b.prismatic ? b.axis.dot(ff) : b.axis.dot(fn);
    for (std::size_t j = i; j > 0; --j) {  // carry F to body j − 1: f' = R_j f, n' = R_j n + p_j × f'
      ff = R_[j] * ff;
      fn = R_[j] * fn + p_[j].cross(ff);
      const ChainBody& bj = bodies_[j - 1];
      const auto row = static_cast<Eigen::Index>(j - 1);
      m(row, col) = m(col, row) = bj.prismatic ? bj.axis.dot(ff) : bj.axis.dot(fn);
    }
  }
}

void RigidBodyChain::forward_dynamics(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& dq,
                                      const Eigen::Ref<const Eigen::VectorXd>& tau, Eigen::Ref<Eigen::VectorXd> ddq) const {
  place(q);  // once for both
  placed_mass_matrix(m_);
  placed_bias(dq, rhs_);
  ddq = tau - rhs_;
  llt_.compute(m_);
  llt_.solveInPlace(ddq);
}

Eigen::Vector3d RigidBodyChain::tool_position(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  place(q);
  Matrix3d R = Matrix3d::Identity();
  Vector3d p = Vector3d::Zero();
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    p += R * p_[i];
    R = R * R_[i];
  }
  return p + R * tool_.translation();
}

}  // namespace fdcmac
