// UrdfArm::Regressor: Y(q, q̇, v, a) of any serial chain (see urdf_arm.hpp for the law), by a
// Newton–Euler recursion written in the inertial parameters (Atkeson, An and Hollerbach 1986):
// the spatial force of segment s is linear in its θ_s, F_s = K_s θ_s (K_s 6 × 10, from the
// segment's velocities and acceleration), and τ_j = S_jᵀ Σ_{s ≥ j} F_s with everything in the base
// frame, so Y's block (j, s) is S_jᵀ K_s: one forward pass, O(n) in the joints (and the
// n × 10 S entries of Y). The Christoffel C comes from the symmetric bilinear form of the
// velocity terms, in one pass with the velocities of q̇ and of v (below).
// The oracle (regressor_kdl, for the tests): the dynamics are linear in each segment's inertia
// (m, h = m·c, I about the segment origin), and KDL's RigidBodyInertia is linear in the same
// three (its + and scalar * act on m, h, I), so the chain whose only inertia is the unit
// parameter e_k has inverse dynamics Y e_k, column k of Y. That chain needs only the segments up
// to the parameter's own: the later ones carry no mass and transmit no wrench. Three KDL RNE
// passes per column.
#include "fdcmac/model/urdf_arm.hpp"

#include "fdcmac/model/urdf_arm_impl.hpp"

#include <array>
#include <memory>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace fdcmac {

namespace {

constexpr int kPerSegment = 10;

// The inertia with parameter k (0 … 9, the order of urdf_arm.hpp) one and every other zero.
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

// θ_s of one segment's inertia, in the order of urdf_arm.hpp.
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
// K goes to the base frame at the base origin (f_b = R f, n_b = R n + p × f_b with the
// segment's pose R, p), and joint j's row over segment s ≥ j is S_jᵀ K_s with S_j = [R a; p × R a]
// (revolute) or [0; R a] (prismatic) at joint j's own pose.
struct FastRegressor {
  struct Seg {
    SegmentMotion motion;
    Eigen::Matrix3d turn_s, turn_c;  // R0 [a]×, R0 [a]×²: R0 Rot(a, θ) = R0 + sθ R0 [a]× + (1 − cθ) R0 [a]×²
  };
  std::vector<Seg> segs;
  Eigen::Vector3d gravity;
  int n = 0;
  // Workspaces, per segment: K in the base frame (n rows of 10 columns, f rows of the first 4;
  // the rotational-inertia columns carry no force), and per joint its axis S in the base frame.
  mutable std::vector<Eigen::Matrix<double, 3, 10>> kn;
  mutable std::vector<Eigen::Matrix<double, 3, 4>> kf;
  mutable std::vector<Eigen::Vector3d> s_n, s_f;
  mutable std::vector<int> segment_of_joint;

  FastRegressor(std::vector<SegmentMotion> motions, const Eigen::Vector3d& g) : gravity(g) {
    for (SegmentMotion& m : motions) {
      Eigen::Matrix3d a;
      a << 0.0, -m.axis(2), m.axis(1), m.axis(2), 0.0, -m.axis(0), -m.axis(1), m.axis(0), 0.0;
      const Eigen::Matrix3d ts = m.R0 * a;
      segs.push_back(Seg{m, ts, ts * a});
      if (m.movable) ++n;
    }
    kn.resize(segs.size());
    kf.resize(segs.size());
    s_n.resize(static_cast<std::size_t>(n));
    s_f.resize(static_cast<std::size_t>(n));
    segment_of_joint.resize(static_cast<std::size_t>(n));
  }

  // y: n × 10·segments, every entry written.
  void operator()(const VecX& q, const VecX& dq, const VecX& vr, const VecX& ar, MatX& y) const {
    using Eigen::Matrix3d;
    using Eigen::Vector3d;
    // V = [w; v] of q̇, W = [w2; v2] of v, A = [al; ac]; the base at rest accelerating by −g.
    Vector3d w = Vector3d::Zero(), v = Vector3d::Zero(), w2 = Vector3d::Zero(), v2 = Vector3d::Zero();
    Vector3d al = Vector3d::Zero(), ac = -gravity;
    Matrix3d Rw = Matrix3d::Identity();  // the segment's pose in the base frame
    Vector3d pw = Vector3d::Zero();
    int j = 0;
    for (std::size_t s = 0; s < segs.size(); ++s) {
      const Seg& g = segs[s];
      const SegmentMotion& m = g.motion;
      Matrix3d R = m.R0;
      Vector3d r = m.p0;
      const Eigen::Index jj = j;
      if (m.movable && !m.prismatic) {
        const double c = std::cos(q(jj)), sn = std::sin(q(jj));
        R += sn * g.turn_s + (1.0 - c) * g.turn_c;
      } else if (m.movable) {
        r += m.R0 * (m.axis * q(jj));
      }
      const Matrix3d Et = R.transpose();  // previous segment's coordinates → this segment's
      v = Et * (v + w.cross(r));
      w = Et * w;
      v2 = Et * (v2 + w2.cross(r));
      w2 = Et * w2;
      ac = Et * (ac + al.cross(r));
      al = Et * al;
      if (m.movable) {
        const Vector3d u = m.axis * dq(jj), u2 = m.axis * vr(jj), ua = m.axis * ar(jj);
        if (m.prismatic) {  // S = [0; a]: V ×m [0; u'] = [0; ω × u']
          v += u;
          v2 += u2;
          ac += ua + 0.5 * (w.cross(u2) + w2.cross(u));
        } else {  // S = [a; 0]: V ×m [u'; 0] = [ω × u'; v × u']
          w += u;
          w2 += u2;
          al += ua + 0.5 * (w.cross(u2) + w2.cross(u));
          ac += 0.5 * (v.cross(u2) + v2.cross(u));
        }
      }
      pw += Rw * r;
      Rw = Rw * R;
      // K in the segment's frame.
      Eigen::Matrix<double, 3, 10> kn_s;
      Eigen::Matrix<double, 3, 4> kf_s;
      kn_s.col(0).setZero();
      kf_s.col(0) = ac + 0.5 * (w.cross(v2) + w2.cross(v));
      Matrix3d nh = 0.5 * (w2 * v.transpose() + w * v2.transpose() - v2 * w.transpose() - v * w2.transpose());
      nh(0, 1) += ac(2);  // − [a]×
      nh(0, 2) -= ac(1);
      nh(1, 0) -= ac(2);
      nh(1, 2) += ac(0);
      nh(2, 0) += ac(1);
      nh(2, 1) -= ac(0);
      Matrix3d fh = 0.5 * (w2 * w.transpose() + w * w2.transpose());
      fh.diagonal().array() -= w.dot(w2);
      fh(0, 1) -= al(2);  // + [α]×
      fh(0, 2) += al(1);
      fh(1, 0) += al(2);
      fh(1, 2) -= al(0);
      fh(2, 0) -= al(1);
      fh(2, 1) += al(0);
      kn_s.middleCols<3>(1) = nh;
      kf_s.rightCols<3>() = fh;
      // I: the six unit symmetric tensors E (Ixx, Ixy, Ixz, Iyy, Iyz, Izz): E x = e_k x_l + e_l x_k
      // (k ≠ l), e_k x_k (k = l).
      static constexpr int kRow[6] = {0, 0, 0, 1, 1, 2}, kCol[6] = {0, 1, 2, 1, 2, 2};
      for (int e = 0; e < 6; ++e) {
        const int k = kRow[e], l = kCol[e];
        Vector3d ea = Vector3d::Zero(), ew = Vector3d::Zero(), ew2 = Vector3d::Zero();
        ea(k) += al(l);
        ew(k) += w(l);
        ew2(k) += w2(l);
        if (k != l) {
          ea(l) += al(k);
          ew(l) += w(k);
          ew2(l) += w2(k);
        }
        kn_s.col(4 + e) = ea + 0.5 * (w.cross(ew2) + w2.cross(ew));
      }
      // To the base frame at the base origin.
      kf[s] = Rw * kf_s;
      kn[s] = Rw * kn_s;
      for (int c = 0; c < 4; ++c) kn[s].col(c) += pw.cross(kf[s].col(c));
      if (m.movable) {
        const auto J = static_cast<std::size_t>(j);
        const Vector3d axis = Rw * m.axis;
        s_n[J] = m.prismatic ? Vector3d::Zero() : axis;
        s_f[J] = m.prismatic ? axis : Vector3d(pw.cross(axis));
        segment_of_joint[J] = static_cast<int>(s);
        ++j;
      }
    }
    y.setZero();
    for (int jt = 0; jt < n; ++jt) {
      const auto J = static_cast<std::size_t>(jt);
      for (std::size_t s = static_cast<std::size_t>(segment_of_joint[J]); s < segs.size(); ++s) {
        auto row = y.row(jt).segment<10>(static_cast<Eigen::Index>(10 * s));
        row.noalias() = s_n[J].transpose() * kn[s];
        row.head<4>().noalias() += s_f[J].transpose() * kf[s];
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

struct UrdfArm::Regressor::Impl {
  int n = 0;
  int parameters = 0;
  std::unique_ptr<FastRegressor> fast;                      // regressor()
  std::vector<std::unique_ptr<RegressorColumn>> columns;  // regressor_kdl()
  VecX theta;
  std::vector<std::string> names;
};

UrdfArm::Regressor::Regressor(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
UrdfArm::Regressor::Regressor(Regressor&&) noexcept = default;
UrdfArm::Regressor& UrdfArm::Regressor::operator=(Regressor&&) noexcept = default;
UrdfArm::Regressor::~Regressor() = default;

int UrdfArm::Regressor::joints() const { return impl_->n; }
int UrdfArm::Regressor::parameters() const { return impl_->parameters; }
const VecX& UrdfArm::Regressor::parameters_of_arm() const { return impl_->theta; }
const std::vector<std::string>& UrdfArm::Regressor::parameter_names() const { return impl_->names; }

MatX UrdfArm::Regressor::operator()(const VecX& q, const VecX& dq, const VecX& v, const VecX& a) const {
  const int n = impl_->n;
  for (const VecX* x : {&q, &dq, &v, &a}) {
    if (x->size() != n) {
      throw std::invalid_argument(fmt::format("UrdfArm::Regressor: an argument has {} entries, the arm has {} joints", x->size(), n));
    }
  }
  if (impl_->fast) {
    MatX y(n, parameters());
    (*impl_->fast)(q, dq, v, a, y);
    return y;
  }
  MatX y = MatX::Zero(n, parameters());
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
      throw std::runtime_error("UrdfArm::Regressor: KDL CartToJnt failed");
    }
    y.col(static_cast<Eigen::Index>(k)).head(m) = c.out_a.data + 0.25 * (c.out_plus.data - c.out_minus.data);
  }
  return y;
}

// θ, the names and (with `kdl`) the oracle's columns; the recursion otherwise.
UrdfArm::Regressor UrdfArm::make_regressor(bool kdl) const {
  auto r = std::make_unique<Regressor::Impl>();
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
  if (!kdl) r->fast = std::make_unique<FastRegressor>(std::move(motions), impl_->gravity);
  return Regressor(std::move(r));
}

UrdfArm::Regressor UrdfArm::regressor() const { return make_regressor(false); }
UrdfArm::Regressor UrdfArm::regressor_kdl() const { return make_regressor(true); }

}  // namespace fdcmac
