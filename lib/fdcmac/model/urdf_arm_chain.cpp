// rigid_body_chain_from_kdl (model/urdf_arm_impl.hpp): a KDL::Chain as a RigidBodyChain.
// Every movable segment becomes a body whose frame is the segment's tip frame; a fixed segment
// after it is merged into it (its inertia moved into the body's frame), fixed segments before
// the first movable one only move the first body's placement (the base's inertia is ignored, as
// KDL's solvers ignore it), those after the last movable one place the tool frame.
#include "fdcmac/model/urdf_arm_impl.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace fdcmac {
namespace {

Eigen::Matrix3d to_eigen(const KDL::Rotation& r) {
  Eigen::Matrix3d m;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) m(i, j) = r(i, j);
  }
  return m;
}

Eigen::Vector3d to_eigen(const KDL::Vector& v) { return Eigen::Vector3d(v(0), v(1), v(2)); }

BodyInertia to_body_inertia(const KDL::RigidBodyInertia& i) {
  BodyInertia b;
  b.m = i.getMass();
  b.h = b.m * to_eigen(i.getCOG());
  const KDL::RotationalInertia r = i.getRotationalInertia();  // about the reference point (origin)
  for (int k = 0; k < 3; ++k) {
    for (int l = 0; l < 3; ++l) b.I(k, l) = r.data[3 * k + l];
  }
  return b;
}

// ‖a − b‖ over rotation entries and position (m), for the placement check.
double frame_distance(const KDL::Frame& a, const KDL::Frame& b) {
  double d = (a.p - b.p).Norm();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) d = std::max(d, std::abs(a.M(i, j) - b.M(i, j)));
  }
  return d;
}

}  // namespace

SegmentMotion segment_motion(const KDL::Segment& seg, const std::string& source) {
  const KDL::Joint& joint = seg.getJoint();
  SegmentMotion m;
  const KDL::Frame at_zero = seg.pose(0.0);
  m.R0 = to_eigen(at_zero.M);
  m.p0 = to_eigen(at_zero.p);
  if (joint.getType() == KDL::Joint::None) return m;
  m.movable = true;
  m.prismatic = joint.getType() == KDL::Joint::TransAxis || joint.getType() == KDL::Joint::TransX ||
                joint.getType() == KDL::Joint::TransY || joint.getType() == KDL::Joint::TransZ;
  // The axis in the segment's tip frame: pose(q) = pose(0) · Rot(a', q) (or · Trans(a' q)).
  const KDL::Vector axis = at_zero.M.Inverse(joint.JointAxis());
  for (const double q : {0.7, -1.9}) {
    const KDL::Frame motion = m.prismatic ? KDL::Frame(axis * q) : KDL::Frame(KDL::Rotation::Rot2(axis, q));
    if (frame_distance(at_zero * motion, seg.pose(q)) > 1e-12) {
      throw std::logic_error(fmt::format("UrdfArm ({}): joint '{}' does not move its segment about its tip frame's "
                                         "origin; the fast dynamics cannot represent it",
                                         source, joint.getName()));
    }
  }
  m.axis = to_eigen(axis).normalized();
  return m;
}

RigidBodyChain rigid_body_chain_from_kdl(const KDL::Chain& chain, const Eigen::Vector3d& gravity, const std::string& source) {
  std::vector<ChainBody> bodies;
  std::vector<KDL::RigidBodyInertia> inertia;  // per body, in its frame
  KDL::Frame pending = KDL::Frame::Identity();  // the last body's frame (or the base) → here
  for (unsigned s = 0; s < chain.getNrOfSegments(); ++s) {
    const KDL::Segment& seg = chain.getSegment(s);
    const KDL::Frame at_zero = seg.pose(0.0);
    if (seg.getJoint().getType() == KDL::Joint::None) {
      pending = pending * at_zero;
      if (!bodies.empty()) inertia.back() = inertia.back() + pending * seg.getInertia();
      continue;
    }
    const SegmentMotion motion = segment_motion(seg, source);
    ChainBody b;
    const KDL::Frame placed = pending * at_zero;
    b.R0 = to_eigen(placed.M);
    b.p0 = to_eigen(placed.p);
    b.axis = motion.axis;
    b.prismatic = motion.prismatic;
    bodies.push_back(b);
    inertia.push_back(seg.getInertia());
    pending = KDL::Frame::Identity();
  }
  for (std::size_t i = 0; i < bodies.size(); ++i) bodies[i].inertia = to_body_inertia(inertia[i]);
  Eigen::Isometry3d tool = Eigen::Isometry3d::Identity();
  tool.linear() = to_eigen(pending.M);
  tool.translation() = to_eigen(pending.p);
  return RigidBodyChain(std::move(bodies), tool, gravity);
}

}  // namespace fdcmac
