// UrdfArm: URDF (urdfdom) → KDL::Chain → M, V, G, FK, J, J̇q̇ (see the header for the frames).
#include "fdcmac/model/urdf_arm.hpp"

#include "fdcmac/model/urdf_arm_impl.hpp"

#include <cmath>
#include <mutex>
#include <stdexcept>
#include <utility>

#include <console_bridge/console.h>
#include <fmt/format.h>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacdotsolver.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <Eigen/Cholesky>
#include <urdf_parser/urdf_parser.h>

#include "fdcmac/io/config_error.hpp"
#include "fdcmac/io/file_reader.hpp"

namespace fdcmac {

namespace {

KDL::Frame to_kdl(const urdf::Pose& p) {
  return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                    KDL::Vector(p.position.x, p.position.y, p.position.z));
}

KDL::Vector to_kdl(const urdf::Vector3& v) { return KDL::Vector(v.x, v.y, v.z); }

// The link's inertia in its own link frame: URDF gives the mass, the COM (the <inertial>
// origin, in the link frame) and the inertia tensor about the COM in the axes of that origin's
// rotation R. In R's axes the COM is Rᵀ c; rotating the whole body inertia by R gives it in
// link axes with the COM at c.
KDL::RigidBodyInertia link_inertia(const urdf::Link& link) {
  if (!link.inertial) return KDL::RigidBodyInertia::Zero();
  const urdf::Inertial& i = *link.inertial;
  const KDL::Frame origin = to_kdl(i.origin);
  const KDL::RotationalInertia about_com(i.ixx, i.iyy, i.izz, i.ixy, i.ixz, i.iyz);
  return origin.M * KDL::RigidBodyInertia(i.mass, origin.M.Inverse(origin.p), about_com);
}

KDL::Joint to_kdl_joint(const urdf::Joint& joint, const KDL::Frame& origin, const std::string& source) {
  switch (joint.type) {
    case urdf::Joint::FIXED:
      return KDL::Joint(joint.name, KDL::Joint::None);
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS:
      return KDL::Joint(joint.name, origin.p, origin.M * to_kdl(joint.axis), KDL::Joint::RotAxis);
    case urdf::Joint::PRISMATIC:
      return KDL::Joint(joint.name, origin.p, origin.M * to_kdl(joint.axis), KDL::Joint::TransAxis);
    default:
      throw ConfigError(fmt::format("{}: joint '{}' is {}; a serial arm has revolute, continuous, "
                                    "prismatic or fixed joints only",
                                    source, joint.name,
                                    joint.type == urdf::Joint::FLOATING ? "floating"
                                    : joint.type == urdf::Joint::PLANAR ? "planar"
                                                                         : "of unknown type"));
  }
}

// urdfdom reports parse errors through console_bridge; this handler keeps the error text for
// the exception instead of printing it. console_bridge's handler is global: one parse at a time.
class CollectErrors : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) {
      if (!text_.empty()) text_ += "; ";
      text_ += text;
    }
  }
  const std::string& text() const { return text_; }

 private:
  std::string text_;
};

urdf::ModelInterfaceSharedPtr parse(const std::string& xml, const std::string& source) {
  static std::mutex console_mutex;
  const std::lock_guard<std::mutex> lock(console_mutex);
  CollectErrors errors;
  console_bridge::useOutputHandler(&errors);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(xml);
  } catch (const std::exception& e) {
    console_bridge::restorePreviousOutputHandler();
    throw ConfigError(fmt::format("{}: not a valid URDF robot description: {}", source, e.what()));
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    throw ConfigError(fmt::format("{}: not a valid URDF robot description: {}", source,
                                  errors.text().empty() ? "urdfdom gave no reason" : errors.text()));
  }
  return model;
}

}  // namespace

std::unique_ptr<UrdfArm> UrdfArm::from_file(const std::string& path, const Eigen::Vector3d& gravity) {
  std::string xml;
  try {
    xml = read_file(path, "robot description");
  } catch (const FileReadError& e) {
    throw ConfigError(e.what());
  }
  return from_string(xml, path, gravity);
}

std::unique_ptr<UrdfArm> UrdfArm::from_string(const std::string& xml, const std::string& source,
                                               const Eigen::Vector3d& gravity) {
  if (!gravity.allFinite()) throw std::invalid_argument(fmt::format("UrdfArm ({}): gravity must be finite", source));
  const urdf::ModelInterfaceSharedPtr model = parse(xml, source);
  KDL::Chain chain;
  std::vector<std::string> names;
  urdf::LinkConstSharedPtr link = model->getRoot();
  if (!link) throw ConfigError(fmt::format("{}: the robot description has no root link", source));
  // Walk from the base: every link has at most one child (a serial chain).
  while (!link->child_links.empty()) {
    if (link->child_links.size() > 1) {
      std::string children;
      for (const auto& c : link->child_links) children += (children.empty() ? "'" : ", '") + c->name + "'";
      throw ConfigError(fmt::format("{}: link '{}' has {} child links ({}); fdcmac needs a serial "
                                    "chain (every link at most one child)",
                                    source, link->name, link->child_links.size(), children));
    }
    const urdf::LinkConstSharedPtr child = link->child_links.front();
    const urdf::Joint& joint = *child->parent_joint;
    const KDL::Frame origin = to_kdl(joint.parent_to_joint_origin_transform);
    const KDL::Joint kdl_joint = to_kdl_joint(joint, origin, source);
    if (kdl_joint.getType() != KDL::Joint::None) names.push_back(joint.name);
    chain.addSegment(KDL::Segment(child->name, kdl_joint, origin, link_inertia(*child)));
    link = child;
  }
  if (names.empty()) {
    throw ConfigError(fmt::format("{}: the robot description has no movable joint (revolute, "
                                  "continuous or prismatic) from its root link '{}'",
                                  source, model->getRoot()->name));
  }
  auto arm = std::unique_ptr<UrdfArm>(
      new UrdfArm(std::make_unique<Impl>(std::move(chain), std::move(names), source, gravity, 0.0)));
  const MatX m0 = arm->mass_matrix_kdl(VecX::Zero(arm->joints()));
  if (Eigen::LLT<MatX>(m0).info() != Eigen::Success || !(m0.diagonal().minCoeff() > 0.0)) {
    throw ConfigError(fmt::format("{}: the mass matrix at q = 0 is not positive definite: some "
                                  "movable joint moves no mass or inertia",
                                  source));
  }
  return arm;
}

UrdfArm::UrdfArm(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
UrdfArm::~UrdfArm() = default;

int UrdfArm::joints() const { return impl_->n(); }
std::string UrdfArm::source() const { return impl_->source; }
const std::vector<std::string>& UrdfArm::joint_names() const { return impl_->joint_names; }
const Eigen::Vector3d& UrdfArm::gravity_vector() const { return impl_->gravity; }
double UrdfArm::payload() const { return impl_->payload; }

MatX UrdfArm::mass_matrix(const VecX& q) const {
  MatX m(impl_->n(), impl_->n());
  mass_matrix_into(q, m);
  return m;
}

MatX UrdfArm::mass_matrix_kdl(const VecX& q) const {
  impl_->load(q, impl_->q, "q");
  impl_->check(impl_->dynamics.JntToMass(impl_->q, impl_->m), "JntToMass");
  return impl_->m.data;
}

void UrdfArm::mass_matrix_into(const Eigen::Ref<const VecX>& q, Eigen::Ref<MatX> m) const {
  impl_->check_size(q.size(), "q");
  impl_->check_size(m.rows(), "m's rows");
  impl_->check_size(m.cols(), "m's columns");
  impl_->fast.mass_matrix(q, m);
}

void UrdfArm::bias_into(const Eigen::Ref<const VecX>& q, const Eigen::Ref<const VecX>& dq, Eigen::Ref<VecX> out) const {
  impl_->check_size(q.size(), "q");
  impl_->check_size(dq.size(), "dq");
  impl_->check_size(out.size(), "the output");
  impl_->fast.bias(q, dq, out);
}

void UrdfArm::forward_dynamics_into(const Eigen::Ref<const VecX>& q, const Eigen::Ref<const VecX>& dq,
                                    const Eigen::Ref<const VecX>& tau, Eigen::Ref<VecX> ddq) const {
  impl_->check_size(q.size(), "q");
  impl_->check_size(dq.size(), "dq");
  impl_->check_size(tau.size(), "tau");
  impl_->check_size(ddq.size(), "the output");
  impl_->fast.forward_dynamics(q, dq, tau, ddq);
}

Eigen::Vector3d UrdfArm::tool_position(const Eigen::Ref<const VecX>& q) const {
  impl_->check_size(q.size(), "q");
  return impl_->fast.tool_position(q);
}

VecX UrdfArm::coriolis_centrifugal(const VecX& q, const VecX& dq) const {
  impl_->load(q, impl_->q, "q");
  impl_->load(dq, impl_->dq, "dq");
  impl_->check(impl_->dynamics.JntToCoriolis(impl_->q, impl_->dq, impl_->out), "JntToCoriolis");
  return impl_->out.data;
}

VecX UrdfArm::bias(const VecX& q, const VecX& dq) const {
  VecX out(impl_->n());
  bias_into(q, dq, out);
  return out;
}

VecX UrdfArm::bias_kdl(const VecX& q, const VecX& dq) const {
  impl_->load(q, impl_->q, "q");
  impl_->load(dq, impl_->dq, "dq");
  impl_->check(impl_->rne.CartToJnt(impl_->q, impl_->dq, impl_->zero, impl_->no_wrenches, impl_->out), "CartToJnt");
  return impl_->out.data;
}

VecX UrdfArm::gravity(const VecX& q) const {
  impl_->load(q, impl_->q, "q");
  impl_->check(impl_->dynamics.JntToGravity(impl_->q, impl_->out), "JntToGravity");
  return impl_->out.data;
}

Eigen::Isometry3d UrdfArm::tool_pose(const VecX& q) const {
  impl_->load(q, impl_->q, "q");
  KDL::Frame f;
  impl_->check(impl_->fk.JntToCart(impl_->q, f), "JntToCart");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) pose.linear()(r, c) = f.M(r, c);
    pose.translation()(r) = f.p(r);
  }
  return pose;
}

MatX UrdfArm::jacobian(const VecX& q) const {
  impl_->load(q, impl_->q, "q");
  impl_->check(impl_->jac.JntToJac(impl_->q, impl_->j), "JntToJac");
  return impl_->j.data;
}

VecX UrdfArm::jacobian_dot_times_dq(const VecX& q, const VecX& dq) const {
  KDL::JntArrayVel qv(impl_->n());
  impl_->load(q, qv.q, "q");
  impl_->load(dq, qv.qdot, "dq");
  KDL::Twist t;
  impl_->check(impl_->jac_dot.JntToJacDot(qv, t), "JntToJacDot");
  VecX a(6);
  a << t.vel(0), t.vel(1), t.vel(2), t.rot(0), t.rot(1), t.rot(2);
  return a;
}

double UrdfArm::potential_energy(const VecX& q) const {
  impl_->load(q, impl_->q, "q");
  std::vector<KDL::Frame> frames(impl_->chain.getNrOfSegments());
  impl_->check(impl_->fk.JntToCart(impl_->q, frames), "JntToCart");
  const KDL::Vector g(impl_->gravity(0), impl_->gravity(1), impl_->gravity(2));
  double u = 0.0;
  for (unsigned s = 0; s < impl_->chain.getNrOfSegments(); ++s) {
    const KDL::RigidBodyInertia& i = impl_->chain.getSegment(s).getInertia();
    u -= i.getMass() * KDL::dot(g, frames[s] * i.getCOG());
  }
  return u;
}

std::unique_ptr<ArmDynamics> UrdfArm::with_payload(double kg) const {
  if (!std::isfinite(kg) || kg < 0.0) {
    throw std::invalid_argument(fmt::format("UrdfArm ({}): payload must be finite and >= 0 kg, got {}", impl_->source, kg));
  }
  KDL::Chain loaded;
  const unsigned last = impl_->chain.getNrOfSegments() - 1;
  for (unsigned s = 0; s <= last; ++s) {
    const KDL::Segment& seg = impl_->chain.getSegment(s);
    // A point mass at the origin of the last segment's frame, the tool frame.
    const KDL::RigidBodyInertia inertia = s == last ? seg.getInertia() + KDL::RigidBodyInertia(kg) : seg.getInertia();
    loaded.addSegment(KDL::Segment(seg.getName(), seg.getJoint(), seg.getFrameToTip(), inertia));
  }
  return std::unique_ptr<UrdfArm>(new UrdfArm(std::make_unique<Impl>(
      std::move(loaded), impl_->joint_names, impl_->source, impl_->gravity, impl_->payload + kg)));
}

}  // namespace fdcmac
