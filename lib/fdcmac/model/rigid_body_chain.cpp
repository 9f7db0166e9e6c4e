// RigidBodyChain (lib/fdcmac/model/rigid_body_chain.hpp): RNE, composite rigid bodies, Cholesky,
// on the plain 3-vectors and 3×3 matrices of model/rigid_body_chain_math.hpp.
#include "fdcmac/model/rigid_body_chain.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

#include "fdcmac/model/fast_sincos.hpp"
#include "fdcmac/model/rigid_body_chain_math.hpp"

namespace fdcmac {
namespace rigid_body_chain_detail {

using namespace chain3;

// A body's inertia about its frame origin: m, h = m c, and the symmetric I_o as its six entries
// xx, xy, xz, yy, yz, zz.
struct Inertia {
  double m;
  V3 h;
  double xx, xy, xz, yy, yz, zz;
};
inline V3 rotational_times(const Inertia& b, const V3& a) {
  return {b.xx * a.x + b.xy * a.y + b.xz * a.z, b.xy * a.x + b.yy * a.y + b.yz * a.z, b.xz * a.x + b.yz * a.y + b.zz * a.z};
}

// A body in the recursions' frame: the body's frame turned by Q (Q e_z = its axis a), so that
// the joint axis is e_z there and every S, u = S q̇ and Sᵀ F is a component. Placed in its
// parent's turned frame by R0 Rz(q) (revolute) or R0, p0 + R0 e_z q (prismatic), with
// R0 = Q_parentᵀ R0_body Q, p0 = Q_parentᵀ p0_body (Rot(a, q) Q = Q Rz(q)); h and I turned by Qᵀ.
struct Body {
  M3 R0;
  V3 p0;
  bool prismatic;
  Inertia inertia;
};

}  // namespace rigid_body_chain_detail

namespace {

using namespace rigid_body_chain_detail;
using namespace chain3;

// A rotation Q with Q e_z = a (a unit): its columns u, a × u, a with u ⟂ a built from the basis
// vector least along a, so for a signed basis vector a, Q is a signed permutation (exact).
Eigen::Matrix3d turn_to_z(const Eigen::Vector3d& a) {
  Eigen::Index k = 0;
  a.cwiseAbs().minCoeff(&k);
  const Eigen::Vector3d u = a.cross(Eigen::Vector3d::Unit(k)).normalized();
  Eigen::Matrix3d q;
  q.col(0) = u;
  q.col(1) = a.cross(u);
  q.col(2) = a;
  return q;
}

// B (in a child frame placed in its parent by R, r) expressed in the parent frame, with y = R h:
//   h' = y + m r,  I' = R I Rᵀ − m [r]×² − [r]×[y]× − [y]×[r]×   (c' = r + R c)
//                     = R I Rᵀ + (m |r|² + 2 r·y) 1 − z rᵀ − r zᵀ,  z = y + m r / 2
// ([a]×[b]× = b aᵀ − (a·b) 1).
void add_transformed(const Inertia& b, const M3& R, const V3& r, Inertia& into) {
  const V3 y = R * b.h;
  const V3 z = y + (0.5 * b.m) * r;
  into.m += b.m;
  into.h += y + b.m * r;
  // R I Rᵀ: the rows of R I (each I times a row of R, I symmetric), then their dots with R's rows.
  const V3 r0{R.m[0], R.m[1], R.m[2]}, r1{R.m[3], R.m[4], R.m[5]}, r2{R.m[6], R.m[7], R.m[8]};
  const V3 a0 = rotational_times(b, r0), a1 = rotational_times(b, r1), a2 = rotational_times(b, r2);
  const double d = b.m * dot(r, r) + 2.0 * dot(r, y);
  into.xx += dot(a0, r0) + d - 2.0 * z.x * r.x;
  into.yy += dot(a1, r1) + d - 2.0 * z.y * r.y;
  into.zz += dot(a2, r2) + d - 2.0 * z.z * r.z;
  into.xy += dot(a0, r1) - z.x * r.y - r.x * z.y;
  into.xz += dot(a0, r2) - z.x * r.z - r.x * z.z;
  into.yz += dot(a1, r2) - z.y * r.z - r.y * z.z;
}

// In place: the lower triangle of the symmetric positive definite `a` (n×n, column-major, the
// strict upper triangle not read) becomes L with a = L Lᵀ (Cholesky–Banachiewicz). A matrix that
// is not positive definite gives NaN (the square root of a negative pivot), which the
// simulator's divergence check reports.
void cholesky_factor_in_place(Eigen::MatrixXd& a) {
  const Eigen::Index n = a.rows();
  double* const m = a.data();
  for (Eigen::Index j = 0; j < n; ++j) {
    double d = m[j * n + j];
    for (Eigen::Index k = 0; k < j; ++k) d -= m[k * n + j] * m[k * n + j];
    const double ljj = std::sqrt(d);
    m[j * n + j] = ljj;
    for (Eigen::Index i = j + 1; i < n; ++i) {
      double s = m[j * n + i];
      for (Eigen::Index k = 0; k < j; ++k) s -= m[k * n + i] * m[k * n + j];
      m[j * n + i] = s / ljj;
    }
  }
}

// x ← L⁻ᵀ L⁻¹ x for the factor L of cholesky_factor_in_place.
void cholesky_solve(const Eigen::MatrixXd& l, Eigen::Ref<Eigen::VectorXd> x) {
  const Eigen::Index n = l.rows();
  const double* const m = l.data();
  for (Eigen::Index i = 0; i < n; ++i) {  // L y = x
    double s = x(i);
    for (Eigen::Index k = 0; k < i; ++k) s -= m[k * n + i] * x(k);
    x(i) = s / m[i * n + i];
  }
  for (Eigen::Index i = n; i-- > 0;) {  // Lᵀ x = y
    double s = x(i);
    for (Eigen::Index k = i + 1; k < n; ++k) s -= m[i * n + k] * x(k);
    x(i) = s / m[i * n + i];
  }
}

// (L Lᵀ)⁻¹ = L⁻ᵀ L⁻¹ for the factor L of cholesky_factor_in_place: X = L⁻¹ (lower triangular) by
// forward substitution into the lower triangle of `x`, then out(i, k) = Σ_{l ≥ max(i, k)} X(l, i) X(l, k),
// one sum per pair written to both triangles (exactly symmetric).
void cholesky_inverse(const Eigen::MatrixXd& l, Eigen::MatrixXd& x, Eigen::Ref<Eigen::MatrixXd> out) {
  const Eigen::Index n = l.rows();
  const double* const m = l.data();
  double* const xm = x.data();
  for (Eigen::Index j = 0; j < n; ++j) {
    xm[j * n + j] = 1.0 / m[j * n + j];
    for (Eigen::Index i = j + 1; i < n; ++i) {
      double s = 0.0;
      for (Eigen::Index k = j; k < i; ++k) s -= m[k * n + i] * xm[j * n + k];
      xm[j * n + i] = s / m[i * n + i];
    }
  }
  for (Eigen::Index k = 0; k < n; ++k) {
    for (Eigen::Index i = 0; i <= k; ++i) {
      double s = 0.0;
      for (Eigen::Index r = k; r < n; ++r) s += xm[i * n + r] * xm[k * n + r];
      out(i, k) = out(k, i) = s;
    }
  }
}

}  // namespace

struct RigidBodyChain::Work {
  std::vector<Body> bodies;
  V3 gravity;
  V3 tool;  // the tool frame's origin in the last body's turned frame
  // The placements R_i, p_i of the last two q placed (place()): the plant's first RK4 stage is
  // at the q whose tool position the recorder took, with the reference's between. NaN q: none.
  // With each, once asked for: the Cholesky factor of M(q), and V + G at the last q̇ (the
  // forward-model score's M⁻¹ and V + G at the true state are then the plant's first RK4 stage).
  struct Placement {
    Eigen::VectorXd q;
    std::vector<M3> R;
    std::vector<V3> p;
    bool factored = false;
    Eigen::MatrixXd factor;
    bool has_bias = false;
    Eigen::VectorXd bias_dq, bias;
  };
  Placement slots[2];
  int current = 0;
  const std::vector<M3>& R() const { return slots[current].R; }
  const std::vector<V3>& P() const { return slots[current].p; }
  // Per body: the RNE's force n_i, f_i, the composite inertia.
  std::vector<V3> n, f;
  std::vector<Inertia> composite;
  Eigen::MatrixXd inverse_factor;  // L⁻¹ (cholesky_inverse)
};

RigidBodyChain::RigidBodyChain(std::vector<ChainBody> bodies, const Eigen::Isometry3d& tool, const Eigen::Vector3d& gravity)
    : bodies_(std::move(bodies)), tool_(tool), gravity_(gravity) {
  if (bodies_.empty()) throw std::invalid_argument("RigidBodyChain: no bodies");
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    if (!(std::abs(bodies_[i].axis.norm() - 1.0) < 1e-12)) {
      throw std::invalid_argument(fmt::format("RigidBodyChain: the axis of joint {} is not a unit vector", i + 1));
    }
  }
  const std::size_t n = bodies_.size();
  work_ = std::make_shared<Work>();
  Work& w = *work_;
  w.gravity = v3(gravity);
  Eigen::Matrix3d q_parent = Eigen::Matrix3d::Identity();
  for (const ChainBody& b : bodies_) {
    const Eigen::Matrix3d q = turn_to_z(b.axis);
    const BodyInertia& i = b.inertia;
    const Eigen::Vector3d h = q.transpose() * i.h;
    const Eigen::Matrix3d I = q.transpose() * i.I * q;
    w.bodies.push_back(Body{m3(q_parent.transpose() * b.R0 * q), v3(q_parent.transpose() * b.p0), b.prismatic,
                            Inertia{i.m, v3(h), I(0, 0), I(0, 1), I(0, 2), I(1, 1), I(1, 2), I(2, 2)}});
    q_parent = q;
  }
  w.tool = v3(q_parent.transpose() * tool_.translation());
  for (Work::Placement& slot : w.slots) {
    slot.q = Eigen::VectorXd::Constant(static_cast<Eigen::Index>(n), std::numeric_limits<double>::quiet_NaN());
    slot.R.resize(n);
    slot.p.resize(n);
    slot.factor.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
    slot.bias_dq.resize(static_cast<Eigen::Index>(n));
    slot.bias.resize(static_cast<Eigen::Index>(n));
  }
  w.n.resize(n);
  w.f.resize(n);
  w.composite.resize(n);
  w.inverse_factor.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
}

RigidBodyChain::RigidBodyChain(const RigidBodyChain& other)
    : bodies_(other.bodies_),
      tool_(other.tool_),
      gravity_(other.gravity_),
      work_(std::make_shared<Work>(*other.work_)) {}

RigidBodyChain& RigidBodyChain::operator=(const RigidBodyChain& other) {
  if (this != &other) *this = RigidBodyChain(other);
  return *this;
}

RigidBodyChain::RigidBodyChain(RigidBodyChain&&) noexcept = default;
RigidBodyChain& RigidBodyChain::operator=(RigidBodyChain&&) noexcept = default;
RigidBodyChain::~RigidBodyChain() = default;

void RigidBodyChain::place(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  // The placements of the last two q are kept: the controller's M and V + G at one q place once,
  // and so do the recorder's tool position and the next RK4 stage. NaN never compares equal, so a
  // q with a NaN is placed (to NaN) every time.
  Work& w = *work_;
  if ((q.array() == w.slots[w.current].q.array()).all()) return;
  w.current = 1 - w.current;
  Work::Placement& slot = w.slots[w.current];
  if ((q.array() == slot.q.array()).all()) return;
  slot.q = q;
  slot.factored = slot.has_bias = false;
  for (std::size_t i = 0; i < w.bodies.size(); ++i) {
    const Body& b = w.bodies[i];
    const double qi = q(static_cast<Eigen::Index>(i));
    if (b.prismatic) {
      slot.R[i] = b.R0;
      slot.p[i] = b.p0 + qi * V3{b.R0.m[2], b.R0.m[5], b.R0.m[8]};
    } else {  // R0 Rz(q): columns c r0 + s r1, −s r0 + c r1, r2
      const SinCos t = fast_sincos(qi);
      const double c = t.cos, s = t.sin;
      M3& R = slot.R[i];
      for (int r = 0; r < 3; ++r) {
        const double a = b.R0.m[3 * r], d = b.R0.m[3 * r + 1];
        R.m[3 * r] = c * a + s * d;
        R.m[3 * r + 1] = c * d - s * a;
        R.m[3 * r + 2] = b.R0.m[3 * r + 2];
      }
      slot.p[i] = b.p0;
    }
  }
}

void RigidBodyChain::bias(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& dq,
                          Eigen::Ref<Eigen::VectorXd> out) const {
  place(q);
  out = placed_bias(dq);
}

const Eigen::VectorXd& RigidBodyChain::placed_bias(const Eigen::Ref<const Eigen::VectorXd>& dq) const {
  Work::Placement& slot = work_->slots[work_->current];
  if (!slot.has_bias || !(dq.array() == slot.bias_dq.array()).all()) {
    placed_rne(dq, nullptr, slot.bias);
    slot.bias_dq = dq;
    slot.has_bias = true;
  }
  return slot.bias;
}

const Eigen::MatrixXd& RigidBodyChain::placed_factor() const {
  Work::Placement& slot = work_->slots[work_->current];
  if (!slot.factored) {
    placed_mass_matrix(slot.factor);
    cholesky_factor_in_place(slot.factor);
    slot.factored = true;
  }
  return slot.factor;
}

void RigidBodyChain::inverse_dynamics(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& dq,
                                      const Eigen::Ref<const Eigen::VectorXd>& ddq, Eigen::Ref<Eigen::VectorXd> out) const {
  place(q);
  placed_rne(dq, &ddq, out);
}

void RigidBodyChain::placed_rne(const Eigen::Ref<const Eigen::VectorXd>& dq, const Eigen::Ref<const Eigen::VectorXd>* ddq,
                                Eigen::Ref<Eigen::VectorXd> out) const {
  Work& wk = *work_;
  const std::size_t nb = wk.bodies.size();
  // Base: at rest, spatial acceleration [0; −g] (gravity as an upward acceleration of the base).
  V3 w{0.0, 0.0, 0.0}, v{0.0, 0.0, 0.0}, dw{0.0, 0.0, 0.0}, dv = -1.0 * wk.gravity;
  for (std::size_t i = 0; i < nb; ++i) {
    const Body& b = wk.bodies[i];
    const M3& R = wk.R()[i];  // body → parent; Rᵀ: parent → body coordinates
    const V3& r = wk.P()[i];
    const double u = dq(static_cast<Eigen::Index>(i));  // S q̇ = u e_z: x × u e_z = u (x_y, −x_x, 0)
    V3 wi, vi, dwi, dvi;
    if (i == 0) {  // the base at rest: of its motion only the acceleration −g reaches body 0
      wi = vi = dwi = V3{0.0, 0.0, 0.0};
      dvi = transpose_times(R, dv);
    } else {
      wi = transpose_times(R, w);
      vi = transpose_times(R, v + cross(w, r));
      dwi = transpose_times(R, dw);
      dvi = transpose_times(R, dv + cross(dw, r));
    }
    const double a = ddq ? (*ddq)(static_cast<Eigen::Index>(i)) : 0.0;  // A += S q̈
    if (b.prismatic) {
      vi.z += u;
      dvi += V3{u * wi.y, -u * wi.x, a};  // V ×m [0; u] = [0; ω × u]
    } else {
      wi.z += u;
      dwi += V3{u * wi.y, -u * wi.x, a};  // V ×m [u; 0] = [ω × u; v × u]
      dvi += V3{u * vi.y, -u * vi.x, 0.0};
    }
    // F = I A + V ×f (I V), I·[ω; v] = [I_o ω + h × v; m v − h × ω], V ×f [n; f] = [ω × n + v × f; ω × f].
    const Inertia& I = b.inertia;
    const V3 iw = rotational_times(I, wi) + cross(I.h, vi), iv = I.m * vi - cross(I.h, wi);
    wk.n[i] = rotational_times(I, dwi) + cross(I.h, dvi) + cross(wi, iw) + cross(vi, iv);
    wk.f[i] = I.m * dvi - cross(I.h, dwi) + cross(wi, iv);
    w = wi;
    v = vi;
    dw = dwi;
    dv = dvi;
  }
  for (std::size_t i = nb; i-- > 0;) {
    const Body& b = wk.bodies[i];
    out(static_cast<Eigen::Index>(i)) = b.prismatic ? wk.f[i].z : wk.n[i].z;  // Sᵀ F
    if (i > 0) {  // F_{i−1} += X_iᵀ F_i: f' = R f, n' = R n + p × f'
      const V3 fp = wk.R()[i] * wk.f[i];
      wk.f[i - 1] += fp;
      wk.n[i - 1] += wk.R()[i] * wk.n[i] + cross(wk.P()[i], fp);
    }
  }
}

void RigidBodyChain::mass_matrix(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::MatrixXd> m) const {
  place(q);
  placed_mass_matrix(m);
}

void RigidBodyChain::placed_mass_matrix(Eigen::Ref<Eigen::MatrixXd> m) const {
  Work& wk = *work_;
  const std::size_t nb = wk.bodies.size();
  for (std::size_t i = nb; i-- > 0;) {
    wk.composite[i] = wk.bodies[i].inertia;
    if (i + 1 < nb) add_transformed(wk.composite[i + 1], wk.R()[i + 1], wk.P()[i + 1], wk.composite[i]);
  }
  for (std::size_t i = 0; i < nb; ++i) {
    const Body& b = wk.bodies[i];
    const Inertia& c = wk.composite[i];
    // F = Ic S: revolute S = [e_z; 0] → [I e_z; −h × e_z]; prismatic S = [0; e_z] → [h × e_z; m e_z].
    V3 fn = b.prismatic ? V3{c.h.y, -c.h.x, 0.0} : V3{c.xz, c.yz, c.zz};
    V3 ff = b.prismatic ? V3{0.0, 0.0, c.m} : V3{-c.h.y, c.h.x, 0.0};
    const auto col = static_cast<Eigen::Index>(i);
    m(col, col) = b.prismatic ? ff.z : fn.z;
    for (std::size_t j = i; j > 1; --j) {  // carry F to body j − 1: f' = R_j f, n' = R_j n + p_j × f'
      ff = wk.R()[j] * ff;
      fn = wk.R()[j] * fn + cross(wk.P()[j], ff);
      const Body& bj = wk.bodies[j - 1];
      const auto row = static_cast<Eigen::Index>(j - 1);
      m(row, col) = m(col, row) = bj.prismatic ? ff.z : fn.z;
    }
    if (i > 0) {  // the last carry, to body 0: only the component M(0, i) reads, the same sums
      const M3& R = wk.R()[1];
      const V3& p = wk.P()[1];
      double entry;
      if (wk.bodies[0].prismatic) {
        entry = R.m[6] * ff.x + R.m[7] * ff.y + R.m[8] * ff.z;
      } else {
        const double fx = R.m[0] * ff.x + R.m[1] * ff.y + R.m[2] * ff.z, fy = R.m[3] * ff.x + R.m[4] * ff.y + R.m[5] * ff.z;
        entry = (R.m[6] * fn.x + R.m[7] * fn.y + R.m[8] * fn.z) + (p.x * fy - p.y * fx);
      }
      m(0, col) = m(col, 0) = entry;
    }
  }
}

void RigidBodyChain::forward_dynamics(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& dq,
                                      const Eigen::Ref<const Eigen::VectorXd>& tau, Eigen::Ref<Eigen::VectorXd> ddq) const {
  place(q);  // once for both
  const Eigen::MatrixXd& l = placed_factor();
  ddq = tau - placed_bias(dq);
  cholesky_solve(l, ddq);
}

void RigidBodyChain::inverse_mass_matrix(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::MatrixXd> out) const {
  place(q);
  cholesky_inverse(placed_factor(), work_->inverse_factor, out);
}

Eigen::Vector3d RigidBodyChain::tool_position(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  place(q);
  const Work& wk = *work_;
  // Inwards, the point carried from the last body's frame to the base: p ← p_i + R_i p (one
  // matrix–vector product per body, no matrix–matrix product).
  V3 p = wk.tool;
  for (std::size_t i = wk.bodies.size(); i-- > 0;) p = wk.P()[i] + wk.R()[i] * p;
  return Eigen::Vector3d(p.x, p.y, p.z);
}

}  // namespace fdcmac
