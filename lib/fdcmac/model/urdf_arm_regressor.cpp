// ChainRegressor: Y(q, q̇, v, a) of any serial chain (see arm_regressor_chain.hpp for the law), by a
// Newton–Euler recursion written in the inertial parameters (Atkeson, An and Hollerbach 1986):
// the spatial force of segment s is linear in its θ_s, F_s = K_s θ_s (K_s 6 × 10, from the
// segment's velocities and acceleration), and τ_j = S_jᵀ Σ_{s ≥ j} F_s with everything in the base
// frame, so Y's block (j, s) is S_jᵀ K_s: one forward pass over the segments (the joint axes
// carried along, O(n²) 3-vector transforms, and the n × 10 S entries of Y). The Christoffel C comes from the symmetric bilinear form of the
// velocity terms, in one pass with the velocities of q̇ and of v (below).
// The oracle (regressor_kdl, for the tests): the dynamics are linear in each segment's inertia
// (m, h = m·c, I about the segment origin), and KDL's RigidBodyInertia is linear in the same
// three (its + and scalar * act on m, h, I), so the chain whose only inertia is the unit
// parameter e_k has inverse dynamics Y e_k, column k of Y. That chain needs only the segments up
// to the parameter's own: the later ones carry no mass and transmit no wrench. Three KDL RNE
// passes per column.
#include "fdcmac/model/arm_regressor_chain.hpp"

#include "fdcmac/model/urdf_arm.hpp"
#include "fdcmac/model/urdf_arm_impl.hpp"
#include "fdcmac/model/rigid_body_chain_math.hpp"
#include "fdcmac/model/fast_sincos.hpp"

#include <array>
#include <cmath>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>

namespace fdcmac {

namespace {

constexpr int kPerSegment = ChainRegressor::kPerSegment;

// The inertia with parameter k (0 … 9, the order of arm_regressor_chain.hpp) one and every other zero.
KDL::RigidBodyInertia unit_inertia(int k) {
  if (k == 0) return KDL::RigidBodyInertia(1.0);  // m = 1, h = 0, I = 0
  if (k <= 3) {
    // m = 1 at c = e gives h = e and the parallel-axis term in I; remove m and that I.
    KDL::Vector e = KDL::Vector::Zero();
    e(k - 1) = 1.0;
    const KDL::RigidBodyInertia at_e(1.0, e);
    return at_e + (-1.0) * KDL::RigidBodyInertia(1.0) +
           (-1.0) * KDL::RigidBodyInertia(0.0, KDL::Vector::Zero(), at_e.getRotationalInertia());
  }
  // A massless body is its rotational inertia about the origin: RotationalInertia(Ixx, Iyy, Izz, Ixy, Ixz, Iyz).
  static const std::array<std::array<double, 6>, 6> units{{{1, 0, 0, 0, 0, 0},    // Ixx
                                                            {0, 0, 0, 1, 0, 0},    // Ixy
                                                            {0, 0, 0, 0, 1, 0},    // Ixz
                                                            {0, 1, 0, 0, 0, 0},    // Iyy
                                                            {0, 0, 0, 0, 0, 1},    // Iyz
                                                            {0, 0, 1, 0, 0, 0}}};  // Izz
  const auto& u = units[static_cast<std::size_t>(k - 4)];
  return KDL::RigidBodyInertia(0.0, KDL::Vector::Zero(), KDL::RotationalInertia(u[0], u[1], u[2], u[3], u[4], u[5]));
}

// θ_s of one segment's inertia, in the order of arm_regressor_chain.hpp.
std::array<double, kPerSegment> parameters_of(const KDL::RigidBodyInertia& i) {
  const double m = i.getMass();
  const KDL::Vector h = i.getCOG() * m;
  const KDL::RotationalInertia r = i.getRotationalInertia();  // about the segment origin
  return {m, h(0), h(1), h(2), r.data[0], r.data[1], r.data[2], r.data[4], r.data[5], r.data[8]};
}

const std::array<const char*, kPerSegment> kSuffix{"m_kg",     "mcx_kg_m",   "mcy_kg_m",   "mcz_kg_m",   "ixx_kg_m2",
                                                   "ixy_kg_m2", "ixz_kg_m2", "iyy_kg_m2", "iyz_kg_m2", "izz_kg_m2"};

}  // namespace

// The recursion. Segment s is placed in segment s − 1 (the base for s = 0) by R_s, r_s
// (SegmentMotion); spatial vectors as in rigid_body_chain.hpp: motion [ω; v], force [n; f], in
// the segment's frame. Velocities from q̇ (V = [ω; v]) and from v (W = [ω'; v']), and
//   A_s = X_s A_{s−1} + S_s a_s + ½ (V_s ×m S_s v_s + W_s ×m S_s q̇_s),  A_base = [0; −g],
// the acceleration whose inverse dynamics is M a + G + the symmetric bilinear form of the
// velocity terms, which is C(q, q̇) v with C the Christoffel matrix (C_ijk symmetric in j, k). With
// a unit inertia of parameters θ = (m, h, I),  I·[x; y] = [I x + h × y; m y − h × x]:
//   F = I·A + ½ (V ×f I·W + W ×f I·V),  [ω; v] ×f [n; f] = [ω × n + v × f; ω × f],
// which expands (x × (h × y) = h (x·y) − y (x·h)) to the columns of K = [n; f]:
//   m:  n = 0,  f = a + ½ (ω × v' + ω' × v)
//   h:  n = (−[a]× + ½ (ω' vᵀ + ω v'ᵀ − v' ωᵀ − v ω'ᵀ)) h,  f = ([α]× − (ω·ω') 1 + ½ (ω' ωᵀ + ω ω'ᵀ)) h
//   I:  n = I α + ½ (ω × I ω' + ω' × I ω),  f = 0          (A = [α; a]).
// Joint j's entries over segment s ≥ j are S_jᵀ K_s with S_j, joint j's motion axis ([a; 0]
// revolute, [0; a] prismatic, in its own segment's frame), carried to segment s's frame as a
// velocity is; the n × 10 entries of a segment before joint j are 0.
struct FastRegressor {
  struct Seg {
    chain3::M3 R0, turn_s, turn_c;  // R0, R0 [a]×, R0 [a]×²: R0 Rot(a, θ) = R0 + sθ R0 [a]× + (1 − cθ) R0 [a]×²
    chain3::V3 p0, axis;
    bool movable, prismatic;
  };
  std::vector<Seg> segs;
  chain3::V3 gravity;
  int n = 0;
  // Workspace: per joint its S = [a; m] in the current segment's frame.
  mutable std::vector<chain3::V3> s_n, s_f;

  FastRegressor(const std::vector<SegmentMotion>& motions, const Eigen::Vector3d& g) : gravity(chain3::v3(g)) {
    for (const SegmentMotion& m : motions) {
      Eigen::Matrix3d a;
      a << 0.0, -m.axis(2), m.axis(1), m.axis(2), 0.0, -m.axis(0), -m.axis(1), m.axis(0), 0.0;
      const Eigen::Matrix3d ts = m.R0 * a;
      segs.push_back(Seg{chain3::m3(m.R0), chain3::m3(ts), chain3::m3(ts * a), chain3::v3(m.p0), chain3::v3(m.axis), m.movable, m.prismatic});
      if (m.movable) ++n;
    }
    s_n.resize(static_cast<std::size_t>(n));
    s_f.resize(static_cast<std::size_t>(n));
  }

  // y: n × 10·segments, every entry written.
  void operator()(const VecX& q, const VecX& dq, const VecX& vr, const VecX& ar, MatX& y) const {
    using namespace chain3;
    const V3 zero{0.0, 0.0, 0.0};
    // V = [w; v] of q̇, W = [w2; v2] of v, A = [al; ac]; the base at rest accelerating by −g.
    V3 w = zero, v = zero, w2 = zero, v2 = zero, al = zero, ac = -1.0 * gravity;
    int j = 0;
    for (std::size_t s = 0; s < segs.size(); ++s) {
      const Seg& g = segs[s];
      M3 R = g.R0;
      V3 r = g.p0;
      const Eigen::Index jj = j;
      if (g.movable && !g.prismatic) {
        const SinCos t = fast_sincos(q(jj));
        const double c = t.cos, sn = t.sin, oc = 1.0 - c;
        for (int k = 0; k < 9; ++k) R.m[k] += sn * g.turn_s.m[k] + oc * g.turn_c.m[k];
      } else if (g.movable) {
        r += g.R0 * (q(jj) * g.axis);
      }
      // The previous segment's coordinates → this segment's (Rᵀ), moved to its origin.
      v = transpose_times(R, v + cross(w, r));
      w = transpose_times(R, w);
      v2 = transpose_times(R, v2 + cross(w2, r));
      w2 = transpose_times(R, w2);
      ac = transpose_times(R, ac + cross(al, r));
      al = transpose_times(R, al);
      if (g.movable) {
        const V3 u = dq(jj) * g.axis, u2 = vr(jj) * g.axis, ua = ar(jj) * g.axis;
        if (g.prismatic) {  // S = [0; a]: V ×m [0; u'] = [0; ω × u']
          v += u;
          v2 += u2;
          ac += ua + 0.5 * (cross(w, u2) + cross(w2, u));
        } else {  // S = [a; 0]: V ×m [u'; 0] = [ω × u'; v × u']
          w += u;
          w2 += u2;
          al += ua + 0.5 * (cross(w, u2) + cross(w2, u));
          ac += 0.5 * (cross(v, u2) + cross(v2, u));
        }
      }
      // K in the segment's frame, column by column (the head of this file).
      std::array<V3, kPerSegment> n_s;
      std::array<V3, 4> f_s;
      n_s[0] = zero;
      f_s[0] = ac + 0.5 * (cross(w, v2) + cross(w2, v));
      const double ww2 = dot(w, w2);
      const double wk[3] = {w.x, w.y, w.z}, w2k[3] = {w2.x, w2.y, w2.z}, vk[3] = {v.x, v.y, v.z}, v2k[3] = {v2.x, v2.y, v2.z};
      for (int k = 0; k < 3; ++k) {
        V3 e = zero;
        (&e.x)[k] = 1.0;
        // (−[a]× + ½ (ω' vᵀ + ω v'ᵀ − v' ωᵀ − v ω'ᵀ)) e_k,  ([α]× − (ω·ω') 1 + ½ (ω' ωᵀ + ω ω'ᵀ)) e_k
        n_s[static_cast<std::size_t>(1 + k)] = cross(e, ac) + 0.5 * (vk[k] * w2 + v2k[k] * w - wk[k] * v2 - w2k[k] * v);
        f_s[static_cast<std::size_t>(1 + k)] = cross(al, e) - ww2 * e + 0.5 * (wk[k] * w2 + w2k[k] * w);
      }
      // I: the six unit symmetric tensors E (Ixx, Ixy, Ixz, Iyy, Iyz, Izz): E x = e_k x_l + e_l x_k
      // (k ≠ l), e_k x_k (k = l); n = E α + ½ (ω × E ω' + ω' × E ω), with c_k = ω × e_k and
      // d_k = ω' × e_k:  n = α_k e_k + ½ (ω'_k c_k + ω_k d_k)  (k = l),
      //                  n = α_l e_k + α_k e_l + ½ (ω'_l c_k + ω'_k c_l + ω_l d_k + ω_k d_l)  (k ≠ l).
      const V3 c[3] = {{0.0, w.z, -w.y}, {-w.z, 0.0, w.x}, {w.y, -w.x, 0.0}};
      const V3 d[3] = {{0.0, w2.z, -w2.y}, {-w2.z, 0.0, w2.x}, {w2.y, -w2.x, 0.0}};
      static constexpr int kRow[6] = {0, 0, 0, 1, 1, 2}, kCol[6] = {0, 1, 2, 1, 2, 2};
      const double alk[3] = {al.x, al.y, al.z};
      for (int e = 0; e < 6; ++e) {
        const int k = kRow[e], l = kCol[e];
        V3 col;
        if (k == l) {
          col = 0.5 * (w2k[k] * c[k] + wk[k] * d[k]);
          (&col.x)[k] += alk[k];
        } else {
          col = 0.5 * (w2k[l] * c[k] + w2k[k] * c[l] + wk[l] * d[k] + wk[k] * d[l]);
          (&col.x)[k] += alk[l];
          (&col.x)[l] += alk[k];
        }
        n_s[static_cast<std::size_t>(4 + e)] = col;
      }
      // The joints so far as motion axes S = [a; m] in this segment's frame (a' = Rᵀ a,
      // m' = Rᵀ (m + a × r), as the velocities), this segment's own joint [e; 0] (revolute) or
      // [0; e] (prismatic) added; then Y(j, 10 s + c) = a_j·n_c + m_j·f_c, 0 for the joints after.
      for (int jt = 0; jt < j; ++jt) {
        const auto J = static_cast<std::size_t>(jt);
        s_f[J] = transpose_times(R, s_f[J] + cross(s_n[J], r));
        s_n[J] = transpose_times(R, s_n[J]);
      }
      if (g.movable) {
        const auto J = static_cast<std::size_t>(j);
        s_n[J] = g.prismatic ? zero : g.axis;
        s_f[J] = g.prismatic ? g.axis : zero;
        ++j;
      }
      const auto stride = static_cast<std::size_t>(n);
      double* const block = y.data() + static_cast<std::size_t>(kPerSegment) * s * stride;
      for (int jt = 0; jt < n; ++jt) {
        double* const row = block + jt;
        if (jt >= j) {
          for (std::size_t c = 0; c < static_cast<std::size_t>(kPerSegment); ++c) row[c * stride] = 0.0;
          continue;
        }
        const V3 sa = s_n[static_cast<std::size_t>(jt)], sm = s_f[static_cast<std::size_t>(jt)];
        for (std::size_t c = 0; c < 4; ++c) row[c * stride] = dot(sa, n_s[c]) + dot(sm, f_s[c]);
        for (std::size_t c = 4; c < static_cast<std::size_t>(kPerSegment); ++c) row[c * stride] = dot(sa, n_s[c]);
      }
    }
  }
};

// One column: the chain up to the parameter's segment, with that unit inertia only, and its solvers.
struct RegressorColumn {
  RegressorColumn(KDL::Chain c, const KDL::Vector& g)
      : chain(std::move(c)),
        joints(chain.getNrOfJoints()),
        with_gravity(chain, g),
        without_gravity(chain, KDL::Vector::Zero()),
        q(joints),
        zero(joints),
        a(joints),
        plus(joints),
        minus(joints),
        out_a(joints),
        out_plus(joints),
        out_minus(joints),
        no_wrenches(chain.getNrOfSegments(), KDL::Wrench::Zero()) {
    zero.data.setZero();
  }
  KDL::Chain chain;  // the solvers keep a reference: a column lives behind a pointer
  unsigned joints;
  KDL::ChainIdSolver_RNE with_gravity, without_gravity;
  KDL::JntArray q, zero, a, plus, minus, out_a, out_plus, out_minus;
  KDL::Wrenches no_wrenches;
};

struct ChainRegressor::Impl {
  int n = 0;
  int parameters = 0;
  std::unique_ptr<FastRegressor> fast;                      // regressor()
  std::vector<std::unique_ptr<RegressorColumn>> columns;  // regressor_kdl()
  VecX theta;
  std::vector<std::string> names;
  std::vector<EstimateColumn> estimates;
  mutable MatX y;  // operator()'s workspace
};

namespace {

const UrdfArm& chain_of(const ArmDynamics& model) {
  const auto* urdf = dynamic_cast<const UrdfArm*>(&model);
  if (urdf == nullptr) {
    throw std::invalid_argument("the regressor of an n-joint arm needs a model from a robot description (UrdfArm), got " +
                                model.source());
  }
  return *urdf;
}

}  // namespace

ChainRegressor::ChainRegressor(const ArmDynamics& model) : ChainRegressor(chain_of(model).regressor()) {}
ChainRegressor::ChainRegressor(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
ChainRegressor::ChainRegressor(ChainRegressor&&) noexcept = default;
ChainRegressor::~ChainRegressor() = default;

int ChainRegressor::joints() const { return impl_->n; }
int ChainRegressor::parameters() const { return impl_->parameters; }
const VecX& ChainRegressor::parameters_of_arm() const { return impl_->theta; }
const std::vector<std::string>& ChainRegressor::parameter_names() const { return impl_->names; }
const std::vector<EstimateColumn>& ChainRegressor::estimate_columns() const { return impl_->estimates; }

std::optional<double> ChainRegressor::total_mass(const VecX& theta) {
  double mass = 0.0;
  for (Eigen::Index k = 0; k < theta.size(); k += kPerSegment) mass += theta(k);
  return mass;
}

const MatX& ChainRegressor::operator()(const VecX& q, const VecX& dq, const VecX& v, const VecX& a) const {
  const int n = impl_->n;
  for (const VecX* x : {&q, &dq, &v, &a}) {
    if (x->size() != n) {
      throw std::invalid_argument(fmt::format("ChainRegressor: an argument has {} entries, the arm has {} joints", x->size(), n));
    }
  }
  MatX& y = impl_->y;
  y.resize(n, parameters());  // nothing allocated when it has the size
  if (impl_->fast) {
    (*impl_->fast)(q, dq, v, a, y);
    return y;
  }
  y.setZero();
  for (std::size_t k = 0; k < impl_->columns.size(); ++k) {
    RegressorColumn& c = *impl_->columns[k];
    const int m = static_cast<int>(c.joints);
    if (m == 0) continue;  // a segment before the first movable joint moves nothing
    c.q.data = q.head(m);
    c.a.data = a.head(m);
    c.plus.data = dq.head(m) + v.head(m);
    c.minus.data = dq.head(m) - v.head(m);
    // M a + G (q̇ = 0), then the velocity terms V(q, q̇ ± v) without gravity.
    if (c.with_gravity.CartToJnt(c.q, c.zero, c.a, c.no_wrenches, c.out_a) < 0 ||
        c.without_gravity.CartToJnt(c.q, c.plus, c.zero, c.no_wrenches, c.out_plus) < 0 ||
        c.without_gravity.CartToJnt(c.q, c.minus, c.zero, c.no_wrenches, c.out_minus) < 0) {
      throw std::runtime_error("ChainRegressor: KDL CartToJnt failed");
    }
    y.col(static_cast<Eigen::Index>(k)).head(m) = c.out_a.data + 0.25 * (c.out_plus.data - c.out_minus.data);
  }
  return y;
}

// θ, the names and (with `kdl`) the oracle's columns; the recursion otherwise.
ChainRegressor UrdfArm::make_regressor(bool kdl) const {
  auto r = std::make_unique<ChainRegressor::Impl>();
  const KDL::Chain& chain = impl_->chain;
  const KDL::Vector g(impl_->gravity(0), impl_->gravity(1), impl_->gravity(2));
  r->n = impl_->n();
  const unsigned segments = chain.getNrOfSegments();
  r->parameters = static_cast<int>(segments) * kPerSegment;
  r->theta.resize(r->parameters);
  std::vector<SegmentMotion> motions;
  for (unsigned s = 0; s < segments; ++s) {
    const std::array<double, kPerSegment> theta = parameters_of(chain.getSegment(s).getInertia());
    motions.push_back(segment_motion(chain.getSegment(s), impl_->source));
    for (int k = 0; k < kPerSegment; ++k) {
      r->theta(static_cast<Eigen::Index>(s) * kPerSegment + k) = theta[static_cast<std::size_t>(k)];
      r->names.push_back(fmt::format("{}_{}", chain.getSegment(s).getName(), kSuffix[static_cast<std::size_t>(k)]));
      r->estimates.push_back(estimate_column(r->names.back()));
      if (!kdl) continue;
      KDL::Chain unit;
      for (unsigned t = 0; t <= s; ++t) {
        const KDL::Segment& seg = chain.getSegment(t);
        unit.addSegment(KDL::Segment(seg.getName(), seg.getJoint(), seg.getFrameToTip(),
                                     t == s ? unit_inertia(k) : KDL::RigidBodyInertia::Zero()));
      }
      r->columns.push_back(std::make_unique<RegressorColumn>(std::move(unit), g));
    }
  }
  if (!kdl) r->fast = std::make_unique<FastRegressor>(motions, impl_->gravity);
  return ChainRegressor(std::move(r));
}

ChainRegressor UrdfArm::regressor() const { return make_regressor(false); }
ChainRegressor UrdfArm::regressor_kdl() const { return make_regressor(true); }

}  // namespace fdcmac
