// RigidBodyChain (lib/fdcmac/model/rigid_body_chain.hpp): RNE, composite rigid bodies, Cholesky,
// on the plain 3-vectors and 3×3 matrices of model/rigid_body_chain_math.hpp.
#include "fdcmac/model/rigid_body_chain.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include <fmt/format.h>

#include "fdcmac/model/fast_sincos.hpp"
#include "fdcmac/model/rigid_body_chain_math.hpp"
#include "fdcmac/model/static_size.hpp"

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
// `turn`: R0 when it is (to 1e-15 in each entry, then taken exactly) the identity or a quarter
// turn about x, y or z (a URDF rpy of ±π/2 is a matrix with entries cos(π/2) ≈ 6e-17): then
// R = R0 Rz(q) is applied as Rz(q) and a signed permutation of the components, 4
// multiplications instead of 9 (SignedPermutation below); `general`: the full R.
enum class Turn : unsigned char { identity, x_plus, x_minus, y_plus, y_minus, z_plus, z_minus, general };
struct Body {
  M3 R0;
  V3 p0;
  bool prismatic;
  Turn turn;
  Inertia inertia;
};

// A placed body's rotation: cos and sin of its joint angle (1, 0 for a prismatic joint), and
// R = R0 Rz(q) written out for a `general` turn.
struct Placed {
  double c, s;
  M3 R;
};

// The symmetric 3×3 R I Rᵀ of a rotational inertia.
struct Sym {
  double xx, xy, xz, yy, yz, zz;
};

template <int K>
double component(const V3& a) {
  if constexpr (K == 0) {
    return a.x;
  } else if constexpr (K == 1) {
    return a.y;
  } else {
    return a.z;
  }
}

// P with P_{r, k_r} = s_r (one non-zero per row): (P y)_r = s_r y_{k_r}, (Pᵀ a)_{k_r} = s_r a_r,
// (P A Pᵀ)_{rt} = s_r s_t A_{k_r k_t}. Signs are ±1: the products are exact.
template <int K0, int K1, int K2, int S0, int S1, int S2>
struct SignedPermutation {
  template <int S>
  static double sign(double v) {
    return S > 0 ? v : -v;
  }
  static V3 apply(const V3& y) { return {sign<S0>(component<K0>(y)), sign<S1>(component<K1>(y)), sign<S2>(component<K2>(y))}; }
  static V3 apply_transpose(const V3& a) {
    double out[3];
    out[K0] = sign<S0>(a.x);
    out[K1] = sign<S1>(a.y);
    out[K2] = sign<S2>(a.z);
    return {out[0], out[1], out[2]};
  }
  static double entry(const Sym& a, int i, int j) {
    const int lo = i < j ? i : j, hi = i < j ? j : i;
    if (lo == 0) return hi == 0 ? a.xx : hi == 1 ? a.xy : a.xz;
    if (lo == 1) return hi == 1 ? a.yy : a.yz;
    return a.zz;
  }
  static Sym sandwich(const Sym& a) {
    return {sign<S0 * S0>(entry(a, K0, K0)), sign<S0 * S1>(entry(a, K0, K1)), sign<S0 * S2>(entry(a, K0, K2)),
            sign<S1 * S1>(entry(a, K1, K1)), sign<S1 * S2>(entry(a, K1, K2)), sign<S2 * S2>(entry(a, K2, K2))};
  }
};
// The quarter turns: Rx(±π/2) (rows e0, ∓e2, ±e1), Ry(±π/2) (rows ±e2, e1, ∓e0), Rz(±π/2)
// (rows ∓e1, ±e0, e2; the first body of a chain whose first axis is z, turned by turn_to_z).
using TurnIdentity = SignedPermutation<0, 1, 2, 1, 1, 1>;
using TurnXPlus = SignedPermutation<0, 2, 1, 1, -1, 1>;
using TurnXMinus = SignedPermutation<0, 2, 1, 1, 1, -1>;
using TurnYPlus = SignedPermutation<2, 1, 0, 1, 1, -1>;
using TurnYMinus = SignedPermutation<2, 1, 0, -1, 1, 1>;
using TurnZPlus = SignedPermutation<1, 0, 2, -1, 1, 1>;
using TurnZMinus = SignedPermutation<1, 0, 2, 1, -1, 1>;

// R = P Rz(q) for a quarter turn P: R a = P (Rz a), Rᵀ a = Rzᵀ (Pᵀ a), R I Rᵀ = P (Rz I Rzᵀ) Pᵀ.
template <class P>
struct TurnedRotation {
  double c, s;
  V3 operator*(const V3& a) const { return P::apply(V3{c * a.x - s * a.y, s * a.x + c * a.y, a.z}); }
  V3 transpose_times(const V3& a) const {
    const V3 b = P::apply_transpose(a);
    return {c * b.x + s * b.y, c * b.y - s * b.x, b.z};
  }
  // R I Rᵀ; Rz's rows (c, −s, 0), (s, c, 0), (0, 0, 1).
  Sym sandwich(const Inertia& i) const {
    const double u0 = c * i.xx - s * i.xy, u1 = c * i.xy - s * i.yy;  // row 0 of Rz I (first two)
    const double w0 = s * i.xx + c * i.xy, w1 = s * i.xy + c * i.yy;  // row 1
    const Sym a{c * u0 - s * u1, s * u0 + c * u1, c * i.xz - s * i.yz, s * w0 + c * w1, s * i.xz + c * i.yz, i.zz};
    return P::sandwich(a);
  }
};

// The full R of a `general` turn.
struct FullRotation {
  const M3& R;
  V3 operator*(const V3& a) const { return R * a; }
  V3 transpose_times(const V3& a) const { return chain3::transpose_times(R, a); }
  Sym sandwich(const Inertia& b) const {
    // The rows of R I (each I times a row of R, I symmetric), then their dots with R's rows.
    const V3 r0{R.m[0], R.m[1], R.m[2]}, r1{R.m[3], R.m[4], R.m[5]}, r2{R.m[6], R.m[7], R.m[8]};
    const V3 a0 = rotational_times(b, r0), a1 = rotational_times(b, r1), a2 = rotational_times(b, r2);
    return {dot(a0, r0), dot(a0, r1), dot(a0, r2), dot(a1, r1), dot(a1, r2), dot(a2, r2)};
  }
};

// f(rotation of body b at placement x), the rotation's type chosen by b's turn.
template <class F>
decltype(auto) with_rotation(const Body& b, const Placed& x, F&& f) {
  switch (b.turn) {
    case Turn::identity: return f(TurnedRotation<TurnIdentity>{x.c, x.s});
    case Turn::x_plus: return f(TurnedRotation<TurnXPlus>{x.c, x.s});
    case Turn::x_minus: return f(TurnedRotation<TurnXMinus>{x.c, x.s});
    case Turn::y_plus: return f(TurnedRotation<TurnYPlus>{x.c, x.s});
    case Turn::y_minus: return f(TurnedRotation<TurnYMinus>{x.c, x.s});
    case Turn::z_plus: return f(TurnedRotation<TurnZPlus>{x.c, x.s});
    case Turn::z_minus: return f(TurnedRotation<TurnZMinus>{x.c, x.s});
    case Turn::general: break;
  }
  return f(FullRotation{x.R});
}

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
template <class Rotation>
void add_transformed(const Inertia& b, const Rotation& R, const V3& r, Inertia& into) {
  const V3 y = R * b.h;
  const V3 z = y + (0.5 * b.m) * r;
  into.m += b.m;
  into.h += y + b.m * r;
  const Sym j = R.sandwich(b);  // R I Rᵀ
  const double d = b.m * dot(r, r) + 2.0 * dot(r, y);
  into.xx += j.xx + d - 2.0 * z.x * r.x;
  into.yy += j.yy + d - 2.0 * z.y * r.y;
  into.zz += j.zz + d - 2.0 * z.z * r.z;
  into.xy += j.xy - z.x * r.y - r.x * z.y;
  into.xz += j.xz - z.x * r.z - r.x * z.z;
  into.yz += j.yz - z.y * r.z - r.y * z.z;
}

// The turn of R0 (see Turn): a quarter turn when every entry is within 1e-15 of it (and R0 is
// then that matrix exactly), else general.
Turn quarter_turn(Eigen::Matrix3d& r0) {
  const auto matches = [&r0](const Eigen::Matrix3d& t) { return ((r0 - t).cwiseAbs().array() <= 1e-15).all(); };
  Eigen::Matrix3d x, y, z;
  x << 1, 0, 0, 0, 0, -1, 0, 1, 0;  // Rx(π/2)
  y << 0, 0, 1, 0, 1, 0, -1, 0, 0;  // Ry(π/2)
  z << 0, -1, 0, 1, 0, 0, 0, 0, 1;  // Rz(π/2)
  const std::pair<Turn, Eigen::Matrix3d> turns[] = {{Turn::identity, Eigen::Matrix3d::Identity()},
                                                    {Turn::x_plus, x},
                                                    {Turn::x_minus, x.transpose()},
                                                    {Turn::y_plus, y},
                                                    {Turn::y_minus, y.transpose()},
                                                    {Turn::z_plus, z},
                                                    {Turn::z_minus, z.transpose()}};
  for (const auto& [turn, t] : turns) {
    if (matches(t)) {
      r0 = t;
      return turn;
    }
  }
  return Turn::general;
}

// In place: the lower triangle of the symmetric positive definite `a` (n×n, column-major, the
// strict upper triangle not read) becomes L with a = L Lᵀ (Cholesky–Banachiewicz). A matrix that
// is not positive definite gives NaN (the square root of a negative pivot), which the
// simulator's divergence check reports.
// N > 0: the size known at compile time (with_static_size; the loops unrolled, the same
// operations in the same order as N = 0, which reads it from `a`).
template <int N>
void cholesky_factor_in_place(Eigen::MatrixXd& a) {
  const Eigen::Index n = N > 0 ? N : a.rows();
  double* const m = a.data();
  FDCMAC_UNROLL
  for (Eigen::Index j = 0; j < n; ++j) {
    double d = m[j * n + j];
    FDCMAC_UNROLL
    for (Eigen::Index k = 0; k < j; ++k) d -= m[k * n + j] * m[k * n + j];
    const double ljj = std::sqrt(d);
    m[j * n + j] = ljj;
    FDCMAC_UNROLL
    for (Eigen::Index i = j + 1; i < n; ++i) {
      double s = m[j * n + i];
      FDCMAC_UNROLL
      for (Eigen::Index k = 0; k < j; ++k) s -= m[k * n + i] * m[k * n + j];
      m[j * n + i] = s / ljj;
    }
  }
}

// x ← L⁻ᵀ L⁻¹ (tau − bias) (N as for cholesky_factor_in_place).
template <int N>
void cholesky_solve(const Eigen::MatrixXd& l, const Eigen::Ref<const Eigen::VectorXd>& tau, const Eigen::VectorXd& bias,
                    Eigen::Ref<Eigen::VectorXd> out) {
  const Eigen::Index n = N > 0 ? N : l.rows();
  const double* const m = l.data();
  double* const x = out.data();
  FDCMAC_UNROLL
  for (Eigen::Index i = 0; i < n; ++i) {  // L y = x
    double s = tau(i) - bias(i);
    FDCMAC_UNROLL
    for (Eigen::Index k = 0; k < i; ++k) s -= m[k * n + i] * x[k];
    x[i] = s / m[i * n + i];
  }
  FDCMAC_UNROLL
  for (Eigen::Index back = 0; back < n; ++back) {  // Lᵀ x = y, i = n − 1 … 0
    const Eigen::Index i = n - 1 - back;
    double s = x[i];
    FDCMAC_UNROLL
    for (Eigen::Index k = i + 1; k < n; ++k) s -= m[i * n + k] * x[k];
    x[i] = s / m[i * n + i];
  }
}

// (L Lᵀ)⁻¹ = L⁻ᵀ L⁻¹ for the factor L of cholesky_factor_in_place: X = L⁻¹ (lower triangular) by
// forward substitution into the lower triangle of `x`, then out(i, k) = Σ_{l ≥ max(i, k)} X(l, i) X(l, k),
// one sum per pair written to both triangles (exactly symmetric). N as for cholesky_factor_in_place.
template <int N>
void cholesky_inverse(const Eigen::MatrixXd& l, Eigen::MatrixXd& x, Eigen::Ref<Eigen::MatrixXd> out) {
  const Eigen::Index n = N > 0 ? N : l.rows();
  const double* const m = l.data();
  double* const xm = x.data();
  FDCMAC_UNROLL
  for (Eigen::Index j = 0; j < n; ++j) {
    xm[j * n + j] = 1.0 / m[j * n + j];
    FDCMAC_UNROLL
    for (Eigen::Index i = j + 1; i < n; ++i) {
      double s = 0.0;
      FDCMAC_UNROLL
      for (Eigen::Index k = j; k < i; ++k) s -= m[k * n + i] * xm[j * n + k];
      xm[j * n + i] = s / m[i * n + i];
    }
  }
  FDCMAC_UNROLL
  for (Eigen::Index k = 0; k < n; ++k) {
    FDCMAC_UNROLL
    for (Eigen::Index i = 0; i <= k; ++i) {
      double s = 0.0;
      FDCMAC_UNROLL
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
    std::vector<Placed> R;
    std::vector<V3> p;
    bool factored = false;
    Eigen::MatrixXd factor;
    bool has_bias = false;
    Eigen::VectorXd bias_dq, bias;
  };
  Placement slots[2];
  int current = 0;
  const std::vector<Placed>& R() const { return slots[current].R; }
  // f(the rotation of body i at the current placement).
  template <class F>
  decltype(auto) rotation(std::size_t i, F&& f) const {
    return with_rotation(bodies[i], slots[current].R[i], std::forward<F>(f));
  }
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
    Eigen::Matrix3d r0 = q_parent.transpose() * b.R0 * q;
    const Turn turn = quarter_turn(r0);
    w.bodies.push_back(Body{m3(r0), v3(q_parent.transpose() * b.p0), b.prismatic, turn,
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
    Placed& x = slot.R[i];
    if (b.prismatic) {
      x.c = 1.0;
      x.s = 0.0;
      x.R = b.R0;
      slot.p[i] = b.p0 + qi * V3{b.R0.m[2], b.R0.m[5], b.R0.m[8]};
    } else {
      const SinCos t = fast_sincos(qi);
      const double c = t.cos, s = t.sin;
      x.c = c;
      x.s = s;
      if (b.turn == Turn::general) {  // R0 Rz(q): columns c r0 + s r1, −s r0 + c r1, r2
        M3& R = x.R;
        for (int r = 0; r < 3; ++r) {
          const double a = b.R0.m[3 * r], d = b.R0.m[3 * r + 1];
          R.m[3 * r] = c * a + s * d;
          R.m[3 * r + 1] = c * d - s * a;
          R.m[3 * r + 2] = b.R0.m[3 * r + 2];
        }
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
    with_static_size(slot.factor.rows(), [&slot](auto size) { cholesky_factor_in_place<decltype(size)::value>(slot.factor); });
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
  // Outwards in the classical form (Luh, Walker and Paul 1980): each body's ω, ω̇ and the linear
  // acceleration a of its frame origin (no linear velocity is carried), then the force on the
  // body about its origin, F = [n; f] with
  //   f = m a + ω̇ × h + ω × (ω × h),   n = I_o ω̇ + ω × (I_o ω) + h × a,
  // the spatial F = I A + V ×f I V of the same motion in fewer products. Base: at rest, a = −g
  // (gravity as an upward acceleration of the base).
  V3 w{0.0, 0.0, 0.0}, dw{0.0, 0.0, 0.0}, acc = -1.0 * wk.gravity;
  for (std::size_t i = 0; i < nb; ++i) {
    const Body& b = wk.bodies[i];
    const V3& r = wk.P()[i];  // body i's origin in its parent's frame
    const double u = dq(static_cast<Eigen::Index>(i));  // q̇ along e_z: x × u e_z = u (x_y, −x_x, 0)
    V3 wi, dwi, ai;
    wk.rotation(i, [&](const auto& R) {  // body → parent; Rᵀ: parent → body coordinates
      if (i == 0) {  // the base at rest: of its motion only the acceleration −g reaches body 0
        wi = dwi = V3{0.0, 0.0, 0.0};
        ai = R.transpose_times(acc);
      } else {  // the origin moves with the parent: a + ω̇ × r + ω × (ω × r)
        wi = R.transpose_times(w);
        dwi = R.transpose_times(dw);
        ai = R.transpose_times(acc + cross(dw, r) + cross(w, cross(w, r)));
      }
    });
    const double qdd = ddq ? (*ddq)(static_cast<Eigen::Index>(i)) : 0.0;
    if (b.prismatic) {  // a += 2 ω × q̇ e_z + q̈ e_z (Coriolis and the slide's own acceleration)
      ai += V3{2.0 * u * wi.y, -2.0 * u * wi.x, qdd};
    } else {  // ω̇ += ω × q̇ e_z + q̈ e_z, ω += q̇ e_z
      dwi += V3{u * wi.y, -u * wi.x, qdd};
      wi.z += u;
    }
    const Inertia& I = b.inertia;
    wk.f[i] = I.m * ai + cross(dwi, I.h) + cross(wi, cross(wi, I.h));
    wk.n[i] = rotational_times(I, dwi) + cross(wi, rotational_times(I, wi)) + cross(I.h, ai);
    w = wi;
    dw = dwi;
    acc = ai;
  }
  for (std::size_t i = nb; i-- > 0;) {
    const Body& b = wk.bodies[i];
    out(static_cast<Eigen::Index>(i)) = b.prismatic ? wk.f[i].z : wk.n[i].z;  // Sᵀ F
    if (i > 0) {  // F_{i−1} += X_iᵀ F_i: f' = R f, n' = R n + p × f'
      wk.rotation(i, [&](const auto& R) {
        const V3 fp = R * wk.f[i];
        wk.f[i - 1] += fp;
        wk.n[i - 1] += R * wk.n[i] + cross(wk.P()[i], fp);
      });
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
    if (i + 1 < nb) {
      wk.rotation(i + 1, [&](const auto& R) { add_transformed(wk.composite[i + 1], R, wk.P()[i + 1], wk.composite[i]); });
    }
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
      wk.rotation(j, [&](const auto& R) {
        ff = R * ff;
        fn = R * fn + cross(wk.P()[j], ff);
      });
      const Body& bj = wk.bodies[j - 1];
      const auto row = static_cast<Eigen::Index>(j - 1);
      m(row, col) = m(col, row) = bj.prismatic ? ff.z : fn.z;
    }
    if (i > 0) {  // the last carry, to body 0: only the component M(0, i) reads
      const V3& p = wk.P()[1];
      wk.rotation(1, [&](const auto& R) {
        const V3 fp = R * ff;
        m(0, col) = m(col, 0) = wk.bodies[0].prismatic ? fp.z : (R * fn).z + (p.x * fp.y - p.y * fp.x);
      });
    }
  }
}

void RigidBodyChain::forward_dynamics(const Eigen::Ref<const Eigen::VectorXd>& q, const Eigen::Ref<const Eigen::VectorXd>& dq,
                                      const Eigen::Ref<const Eigen::VectorXd>& tau, Eigen::Ref<Eigen::VectorXd> ddq) const {
  place(q);  // once for both
  const Eigen::MatrixXd& l = placed_factor();
  const Eigen::VectorXd& bias = placed_bias(dq);
  // ddq may be tau: entry i of tau is read before entry i of ddq is written.
  with_static_size(l.rows(), [&](auto size) { cholesky_solve<decltype(size)::value>(l, tau, bias, ddq); });
}

void RigidBodyChain::inverse_mass_matrix(const Eigen::Ref<const Eigen::VectorXd>& q, Eigen::Ref<Eigen::MatrixXd> out) const {
  place(q);
  const Eigen::MatrixXd& l = placed_factor();
  with_static_size(l.rows(), [&](auto size) { cholesky_inverse<decltype(size)::value>(l, work_->inverse_factor, out); });
}

Eigen::Vector3d RigidBodyChain::tool_position(const Eigen::Ref<const Eigen::VectorXd>& q) const {
  place(q);
  const Work& wk = *work_;
  // Inwards, the point carried from the last body's frame to the base: p ← p_i + R_i p (one
  // matrix–vector product per body, no matrix–matrix product).
  V3 p = wk.tool;
  for (std::size_t i = wk.bodies.size(); i-- > 0;) {
    wk.rotation(i, [&](const auto& R) { p = wk.P()[i] + R * p; });
  }
  return Eigen::Vector3d(p.x, p.y, p.z);
}

}  // namespace fdcmac
