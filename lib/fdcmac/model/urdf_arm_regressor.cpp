// UrdfArm::Regressor: Y(q, q̇, v, a) of any serial chain, built numerically from KDL's recursive
// Newton–Euler inverse dynamics (see urdf_arm.hpp for the law). The dynamics are linear in each
// segment's inertia (m, h = m·c, I about the segment origin), and KDL's RigidBodyInertia is
// linear in the same three (its + and scalar * act on m, h, I), so the chain whose only inertia
// is the unit parameter e_k has inverse dynamics Y e_k, column k of Y. That chain needs only the
// segments up to the parameter's own: the later ones carry no mass and transmit no wrench.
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
  std::vector<std::unique_ptr<RegressorColumn>> columns;
  VecX theta;
  std::vector<std::string> names;
};

UrdfArm::Regressor::Regressor(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
UrdfArm::Regressor::Regressor(Regressor&&) noexcept = default;
UrdfArm::Regressor& UrdfArm::Regressor::operator=(Regressor&&) noexcept = default;
UrdfArm::Regressor::~Regressor() = default;

int UrdfArm::Regressor::joints() const { return impl_->n; }
int UrdfArm::Regressor::parameters() const { return static_cast<int>(impl_->columns.size()); }
const VecX& UrdfArm::Regressor::parameters_of_arm() const { return impl_->theta; }
const std::vector<std::string>& UrdfArm::Regressor::parameter_names() const { return impl_->names; }

MatX UrdfArm::Regressor::operator()(const VecX& q, const VecX& dq, const VecX& v, const VecX& a) const {
  const int n = impl_->n;
  for (const VecX* x : {&q, &dq, &v, &a}) {
    if (x->size() != n) {
      throw std::invalid_argument(fmt::format("UrdfArm::Regressor: an argument has {} entries, the arm has {} joints", x->size(), n));
    }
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

UrdfArm::Regressor UrdfArm::regressor() const {
  auto r = std::make_unique<Regressor::Impl>();
  const KDL::Chain& chain = impl_->chain;
  const KDL::Vector g(impl_->gravity(0), impl_->gravity(1), impl_->gravity(2));
  r->n = impl_->n();
  const unsigned segments = chain.getNrOfSegments();
  r->theta.resize(static_cast<Eigen::Index>(segments) * kPerSegment);
  for (unsigned s = 0; s < segments; ++s) {
    const std::array<double, kPerSegment> theta = parameters_of(chain.getSegment(s).getInertia());
    for (int k = 0; k < kPerSegment; ++k) {
      r->theta(static_cast<Eigen::Index>(s) * kPerSegment + k) = theta[static_cast<std::size_t>(k)];
      r->names.push_back(fmt::format("{}_{}", chain.getSegment(s).getName(), kSuffix[static_cast<std::size_t>(k)]));
      KDL::Chain unit;
      for (unsigned t = 0; t <= s; ++t) {
        const KDL::Segment& seg = chain.getSegment(t);
        unit.addSegment(KDL::Segment(seg.getName(), seg.getJoint(), seg.getFrameToTip(),
                                     t == s ? unit_inertia(k) : KDL::RigidBodyInertia::Zero()));
      }
      r->columns.push_back(std::make_unique<RegressorColumn>(std::move(unit), g));
    }
  }
  return Regressor(std::move(r));
}

}  // namespace fdcmac
