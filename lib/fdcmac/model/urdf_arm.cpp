// UrdfArm: URDF (urdfdom) → KDL::Chain → M, V, G, FK, J, J̇q̇ (see the header for the frames).
#include "fdcmac/model/urdf_arm.hpp"

#include "fdcmac/model/urdf_arm_impl.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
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
#include <Eigen/Eigenvalues>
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

// urdfdom links its tree downwards with shared pointers (a link's child_links). In a file where
// a link is the child of two joints those links form a cycle that is never freed (LeakSanitizer
// found it): the model urdfdom returns is held by a deleter that clears every link's children
// first.
urdf::ModelInterfaceSharedPtr without_cycles_on_release(urdf::ModelInterfaceSharedPtr parsed) {
  if (!parsed) return parsed;
  urdf::ModelInterface* const raw = parsed.get();
  return urdf::ModelInterfaceSharedPtr(raw, [parsed = std::move(parsed)](urdf::ModelInterface* m) mutable {
    for (auto& [name, link] : m->links_) {
      link->child_links.clear();
      link->child_joints.clear();
    }
    parsed.reset();
  });
}

urdf::ModelInterfaceSharedPtr parse(const std::string& xml, const std::string& source) {
  static std::mutex console_mutex;
  const std::lock_guard<std::mutex> lock(console_mutex);
  CollectErrors errors;
  console_bridge::useOutputHandler(&errors);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = without_cycles_on_release(urdf::parseURDF(xml));
  } catch (const std::exception& e) {
    console_bridge::restorePreviousOutputHandler();
    throw ConfigError(fmt::format("{}: not a valid URDF robot description: {}", source, e.what()));
  }
  console_bridge::restorePreviousOutputHandler();
  // urdfdom logs some errors (a malformed <inertial>) and still returns a model without them.
  if (!model || !errors.text().empty()) {
    throw ConfigError(fmt::format("{}: not a valid URDF robot description: {}", source,
                                  errors.text().empty() ? "urdfdom gave no reason" : errors.text()));
  }
  return model;
}


// The bounds checked on the text, before urdfdom builds anything (a description of 30 000
// joints must cost nothing to refuse). `<joint` also counts a transmission's joint references
// and comments: an upper bound on the joints.
void check_size_bounds(const std::string& xml, const std::string& source) {
  if (xml.size() > kMaxDescriptionBytes) {
    throw ConfigError(fmt::format("{}: the robot description has {} bytes, more than the limit {}", source, xml.size(),
                                  kMaxDescriptionBytes));
  }
  std::size_t joints = 0;
  for (std::size_t at = xml.find("<joint"); at != std::string::npos; at = xml.find("<joint", at + 6)) {
    if (++joints > kMaxDescriptionJoints) {
      throw ConfigError(fmt::format("{}: the robot description has more than {} <joint> elements (the limit of a description)",
                                    source, kMaxDescriptionJoints));
    }
  }
}

// Every link is the child of at most one joint, and no joint is its own link's parent: the
// links form a tree (urdfdom keeps the last parent of a link with two, which makes a loop).
void check_tree(const urdf::ModelInterface& model, const std::string& source) {
  std::map<std::string, std::string> parent_of;
  for (const auto& [name, joint] : model.joints_) {
    if (joint->child_link_name == joint->parent_link_name) {
      throw ConfigError(fmt::format("{}: joint '{}' has link '{}' as both parent and child", source, name, joint->child_link_name));
    }
    const auto [it, fresh] = parent_of.emplace(joint->child_link_name, name);
    if (!fresh) {
      throw ConfigError(fmt::format("{}: link '{}' is the child of two joints, '{}' and '{}'; a robot description is a tree "
                                    "(every link at most one parent joint)",
                                    source, joint->child_link_name, it->second, name));
    }
  }
}

std::string number(double x) { return fmt::format("{}", x); }

// mass > 0 (or a massless frame: mass 0, inertia 0), the inertia about the COM symmetric
// positive semi-definite, its principal moments satisfying the triangle inequalities.
void check_inertial(const urdf::Link& link, const std::string& source) {
  if (!link.inertial) return;
  const urdf::Inertial& i = *link.inertial;
  const double values[] = {i.mass, i.ixx, i.ixy, i.ixz, i.iyy, i.iyz, i.izz};
  Eigen::Matrix3d in;
  in << i.ixx, i.ixy, i.ixz, i.ixy, i.iyy, i.iyz, i.ixz, i.iyz, i.izz;
  const std::string tensor = fmt::format("[ixx {}, ixy {}, ixz {}, iyy {}, iyz {}, izz {}] kg m^2", number(i.ixx), number(i.ixy),
                                         number(i.ixz), number(i.iyy), number(i.iyz), number(i.izz));
  for (double v : values) {
    if (!std::isfinite(v)) throw ConfigError(fmt::format("{}: link '{}': its inertial has a non-finite value: mass {} kg, inertia {}", source, link.name, number(i.mass), tensor));
  }
  const bool zero_inertia = in.isZero(0.0);
  if (i.mass == 0.0 && zero_inertia) return;  // a massless frame
  if (!(i.mass > 0.0)) {
    throw ConfigError(fmt::format("{}: link '{}': expected a mass > 0 kg (or mass 0 with a zero inertia, a massless frame), "
                                  "got mass {} kg with inertia {}",
                                  source, link.name, number(i.mass), tensor));
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(in, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d p = eig.eigenvalues();  // ascending
  const double scale = std::max(p.cwiseAbs().maxCoeff(), std::numeric_limits<double>::min());
  const double tol = 1e-9 * scale;
  if (p(0) < -tol) {
    throw ConfigError(fmt::format("{}: link '{}': its inertia {} is not positive semi-definite (principal moments {}, {}, {} kg m^2)",
                                  source, link.name, tensor, number(p(0)), number(p(1)), number(p(2))));
  }
  // Ascending p: p(2) <= p(0) + p(1) is the one inequality that can fail.
  if (p(2) > p(0) + p(1) + tol) {
    throw ConfigError(fmt::format("{}: link '{}': its inertia {} is not that of a physical body: the principal moments {}, {}, {} "
                                  "kg m^2 break the triangle inequality {} > {} + {}",
                                  source, link.name, tensor, number(p(0)), number(p(1)), number(p(2)), number(p(2)),
                                  number(p(0)), number(p(1))));
  }
}

void check_axis(const urdf::Joint& joint, const std::string& source) {
  if (joint.type == urdf::Joint::FIXED || joint.type == urdf::Joint::FLOATING) return;
  const Eigen::Vector3d a(joint.axis.x, joint.axis.y, joint.axis.z);
  if (!a.allFinite() || !(a.norm() > 1e-9)) {
    throw ConfigError(fmt::format("{}: joint '{}': expected a non-zero axis, got <axis xyz=\"{} {} {}\"/>", source, joint.name,
                                  number(a(0)), number(a(1)), number(a(2))));
  }
}

std::string link_list(const urdf::ModelInterface& model) {
  std::vector<std::string> names;
  for (const auto& [name, link] : model.links_) {
    if (names.size() == 20) {
      names.push_back(fmt::format("… ({} in all)", model.links_.size()));
      break;
    }
    names.push_back("'" + name + "'");
  }
  return fmt::format("{}", fmt::join(names, ", "));
}

urdf::LinkConstSharedPtr find_link(const urdf::ModelInterface& model, const std::string& name, const char* role,
                                   const std::string& source) {
  const auto it = model.links_.find(name);
  if (it == model.links_.end()) {
    throw UrdfChainError(fmt::format("{}: the chain's {} '{}' is no link of the description; its links: {}", source, role, name,
                                     link_list(model)),
                         role);
  }
  return it->second;
}

bool movable(const urdf::Joint& j) { return j.type != urdf::Joint::FIXED; }

// The leaves below `base` with the number of movable joints on their path from it, and the
// number of movable joints below `base` (depth first, bounded by the links visited once each).
void leaves_below(const urdf::LinkConstSharedPtr& link, int depth, std::vector<std::pair<urdf::LinkConstSharedPtr, int>>& leaves,
                  int& movable_joints) {
  std::vector<std::pair<urdf::LinkConstSharedPtr, int>> stack{{link, depth}};
  std::size_t visited = 0;
  while (!stack.empty()) {
    const auto [l, d] = stack.back();
    stack.pop_back();
    if (++visited > kMaxDescriptionJoints + 1) break;  // a tree of at most that many joints
    if (l->child_links.empty()) leaves.emplace_back(l, d);
    for (auto c = l->child_links.rbegin(); c != l->child_links.rend(); ++c) {
      const bool m = movable(*(*c)->parent_joint);
      movable_joints += m ? 1 : 0;
      stack.emplace_back(*c, d + (m ? 1 : 0));
    }
  }
}

urdf::LinkConstSharedPtr default_tip(const urdf::LinkConstSharedPtr& base, const std::string& source) {
  std::vector<std::pair<urdf::LinkConstSharedPtr, int>> leaves;
  int all = 0;
  leaves_below(base, 0, leaves, all);
  std::vector<urdf::LinkConstSharedPtr> full;
  for (const auto& [leaf, d] : leaves) {
    if (d == all) full.push_back(leaf);
  }
  if (full.size() == 1 && all > 0) return full.front();
  std::vector<std::string> candidates;
  for (const auto& [leaf, d] : leaves) {
    if (d > 0) candidates.push_back(fmt::format("'{}' ({} of the {} movable joints)", leaf->name, d, all));
  }
  if (candidates.empty()) {
    throw ConfigError(fmt::format("{}: the robot description has no movable joint (revolute, continuous or prismatic) below "
                                  "link '{}'",
                                  source, base->name));
  }
  throw UrdfChainError(fmt::format("{}: the description is a tree with no single tip below '{}' (no one leaf after every "
                                   "movable joint): name the chain's tip link (`tip`); the candidate tips: {}",
                                   source, base->name, fmt::join(candidates, ", ")),
                       "tip");
}

// The links from below `base` down to `tip`, in order.
std::vector<urdf::LinkConstSharedPtr> path_between(const urdf::LinkConstSharedPtr& base, const urdf::LinkConstSharedPtr& tip,
                                                   const std::string& source) {
  std::vector<urdf::LinkConstSharedPtr> path;
  urdf::LinkConstSharedPtr at = tip;
  while (at != base) {
    const urdf::LinkConstSharedPtr parent = at->getParent();
    if (!parent || path.size() > kMaxDescriptionJoints) {
      throw UrdfChainError(fmt::format("{}: the chain's tip '{}' does not hang below its base '{}'", source, tip->name, base->name), "tip");
    }
    path.push_back(at);
    at = parent;
  }
  if (path.empty()) throw UrdfChainError(fmt::format("{}: the chain's base and tip are the same link '{}'", source, base->name), "tip");
  std::reverse(path.begin(), path.end());
  return path;
}

void collect_below(const urdf::Link& link, std::vector<const urdf::Link*>& out) {
  for (const auto& c : link.child_links) {
    if (out.size() > kMaxDescriptionJoints + 1) return;
    out.push_back(c.get());
    collect_below(*c, out);
  }
}

// The links hanging below `link` at their joints' zero positions, as one rigid inertia in
// `link`'s frame.
KDL::RigidBodyInertia subtree_inertia(const urdf::Link& link) {
  KDL::RigidBodyInertia sum = KDL::RigidBodyInertia::Zero();
  std::vector<std::pair<const urdf::Link*, KDL::Frame>> stack{{&link, KDL::Frame::Identity()}};
  std::size_t visited = 0;
  while (!stack.empty() && ++visited <= kMaxDescriptionJoints + 1) {
    const auto [l, f] = stack.back();
    stack.pop_back();
    for (const auto& c : l->child_links) {
      const KDL::Frame fc = f * to_kdl(c->parent_joint->parent_to_joint_origin_transform);
      sum = sum + fc * link_inertia(*c);
      stack.emplace_back(c.get(), fc);
    }
  }
  return sum;
}

UrdfArm::JointLimit joint_limit(const urdf::Joint& joint) {
  UrdfArm::JointLimit l;
  if (!joint.limits) return l;
  l.position = joint.type != urdf::Joint::CONTINUOUS && joint.limits->upper > joint.limits->lower;
  l.lower = joint.limits->lower;
  l.upper = joint.limits->upper;
  l.velocity = std::abs(joint.limits->velocity);
  l.effort = std::abs(joint.limits->effort);
  return l;
}

}  // namespace

std::unique_ptr<UrdfArm> UrdfArm::from_file(const std::string& path, const Eigen::Vector3d& gravity,
                                             const Selection& selection) {
  if (path.empty()) throw ConfigError("expected a robot description file path, got an empty string");
  std::string xml;
  try {
    xml = read_file(path, "robot description", kMaxDescriptionBytes);
  } catch (const FileReadError& e) {
    throw ConfigError(e.what());
  }
  return from_string(xml, path, gravity, selection);
}

std::unique_ptr<UrdfArm> UrdfArm::from_string(const std::string& xml, const std::string& source,
                                               const Eigen::Vector3d& gravity, const Selection& selection) {
  if (!gravity.allFinite()) throw std::invalid_argument(fmt::format("UrdfArm ({}): gravity must be finite", source));
  check_size_bounds(xml, source);
  const urdf::ModelInterfaceSharedPtr model = parse(xml, source);
  check_tree(*model, source);
  for (const auto& [name, link] : model->links_) check_inertial(*link, source);
  for (const auto& [name, joint] : model->joints_) check_axis(*joint, source);

  const urdf::LinkConstSharedPtr base = selection.base.empty() ? model->getRoot() : find_link(*model, selection.base, "base", source);
  if (!base) throw ConfigError(fmt::format("{}: the robot description has no root link", source));
  const urdf::LinkConstSharedPtr tip = selection.tip.empty() ? default_tip(base, source) : find_link(*model, selection.tip, "tip", source);
  const std::vector<urdf::LinkConstSharedPtr> path = path_between(base, tip, source);

  KDL::Chain chain;
  std::vector<std::string> names;
  Impl::Info info;
  info.base = base->name;
  info.tip = tip->name;
  for (const urdf::LinkConstSharedPtr& child : path) {
    const urdf::Joint& joint = *child->parent_joint;
    const KDL::Frame origin = to_kdl(joint.parent_to_joint_origin_transform);
    const KDL::Joint kdl_joint = to_kdl_joint(joint, origin, source);
    KDL::RigidBodyInertia inertia = link_inertia(*child);
    if (child == tip && selection.lump_past_tip) inertia = inertia + subtree_inertia(*child);
    if (kdl_joint.getType() != KDL::Joint::None) {
      names.push_back(joint.name);
      info.limits.push_back(joint_limit(joint));
    }
    chain.addSegment(KDL::Segment(child->name, kdl_joint, origin, inertia));
  }
  if (names.empty()) {
    throw UrdfChainError(fmt::format("{}: the chain from '{}' to '{}' has no movable joint (revolute, continuous or prismatic)",
                                     source, base->name, tip->name),
                         "tip");
  }
  // Every link not on the chain (the base counts as on it), nor lumped into the tip.
  std::vector<const urdf::Link*> kept{base.get()};
  for (const auto& l : path) kept.push_back(l.get());
  if (selection.lump_past_tip) collect_below(*tip, kept);
  for (const auto& [name, link] : model->links_) {
    if (std::find(kept.begin(), kept.end(), link.get()) == kept.end()) {
      info.ignored.emplace_back(name, link->inertial ? link->inertial->mass : 0.0);
    }
  }
  auto impl = std::make_unique<Impl>(std::move(chain), std::move(names), source, gravity, 0.0);
  impl->info = std::move(info);
  auto arm = std::unique_ptr<UrdfArm>(new UrdfArm(std::move(impl)));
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
const std::vector<UrdfArm::JointLimit>& UrdfArm::joint_limits() const { return impl_->info.limits; }

VecX UrdfArm::velocity_limits() const {
  VecX v(static_cast<Eigen::Index>(impl_->info.limits.size()));
  for (std::size_t j = 0; j < impl_->info.limits.size(); ++j) v(static_cast<Eigen::Index>(j)) = impl_->info.limits[j].velocity;
  return v;
}
const std::string& UrdfArm::base_link() const { return impl_->info.base; }
const std::string& UrdfArm::tip_link() const { return impl_->info.tip; }
const std::vector<std::pair<std::string, double>>& UrdfArm::ignored_links() const { return impl_->info.ignored; }

std::vector<UrdfArm::Segment> UrdfArm::segments() const {
  std::vector<Segment> out;
  for (unsigned s = 0; s < impl_->chain.getNrOfSegments(); ++s) {
    const KDL::Segment& seg = impl_->chain.getSegment(s);
    Segment o;
    o.link = seg.getName();
    o.joint = seg.getJoint().getName();
    o.movable = seg.getJoint().getType() != KDL::Joint::None;
    const KDL::RigidBodyInertia& i = seg.getInertia();
    o.mass = i.getMass();
    const KDL::Vector c = i.getCOG();
    o.com = Eigen::Vector3d(c(0), c(1), c(2));
    // KDL keeps the rotational inertia about the frame origin: I_com = I_o − m (|c|² 1 − c cᵀ).
    const KDL::RotationalInertia r = i.getRotationalInertia();
    for (int k = 0; k < 3; ++k) {
      for (int l = 0; l < 3; ++l) o.inertia(k, l) = r.data[3 * k + l];
    }
    o.inertia -= o.mass * (o.com.squaredNorm() * Eigen::Matrix3d::Identity() - o.com * o.com.transpose());
    out.push_back(o);
  }
  return out;
}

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
  impl_->check_sizes({{q.size(), "q"}, {m.rows(), "m's rows"}, {m.cols(), "m's columns"}});
  impl_->fast.mass_matrix(q, m);
}

void UrdfArm::bias_into(const Eigen::Ref<const VecX>& q, const Eigen::Ref<const VecX>& dq, Eigen::Ref<VecX> out) const {
  impl_->check_sizes({{q.size(), "q"}, {dq.size(), "dq"}, {out.size(), "the output"}});
  impl_->fast.bias(q, dq, out);
}

void UrdfArm::forward_dynamics_into(const Eigen::Ref<const VecX>& q, const Eigen::Ref<const VecX>& dq,
                                    const Eigen::Ref<const VecX>& tau, Eigen::Ref<VecX> ddq) const {
  impl_->check_sizes({{q.size(), "q"}, {dq.size(), "dq"}, {tau.size(), "tau"}, {ddq.size(), "the output"}});
  impl_->fast.forward_dynamics(q, dq, tau, ddq);
}

void UrdfArm::inverse_dynamics_into(const Eigen::Ref<const VecX>& q, const Eigen::Ref<const VecX>& dq,
                                    const Eigen::Ref<const VecX>& ddq, Eigen::Ref<VecX> out) const {
  impl_->check_sizes({{q.size(), "q"}, {dq.size(), "dq"}, {ddq.size(), "ddq"}, {out.size(), "the output"}});
  impl_->fast.inverse_dynamics(q, dq, ddq, out);
}

void UrdfArm::inverse_mass_matrix_into(const Eigen::Ref<const VecX>& q, Eigen::Ref<MatX> out) const {
  impl_->check_sizes({{q.size(), "q"}, {out.rows(), "the output's rows"}, {out.cols(), "the output's columns"}});
  impl_->fast.inverse_mass_matrix(q, out);
}

Eigen::Vector3d UrdfArm::tool_position(const Eigen::Ref<const VecX>& q) const {
  impl_->check_sizes({{q.size(), "q"}});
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
  auto impl = std::make_unique<Impl>(std::move(loaded), impl_->joint_names, impl_->source, impl_->gravity, impl_->payload + kg);
  impl->info = impl_->info;
  return std::unique_ptr<UrdfArm>(new UrdfArm(std::move(impl)));
}

}  // namespace fdcmac
