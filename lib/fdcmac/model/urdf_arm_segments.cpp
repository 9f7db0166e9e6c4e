// UrdfArm::with_segments (urdf_arm.hpp): the chain with other segment inertias, the hook of a
// model perturbation (arm_perturbation.hpp).
#include <cmath>
#include <memory>
#include <stdexcept>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include "fdcmac/model/urdf_arm.hpp"
#include "fdcmac/model/urdf_arm_impl.hpp"

namespace fdcmac {

std::unique_ptr<UrdfArm> UrdfArm::with_segments(const std::vector<Segment>& segments) const {
  const unsigned count = impl_->chain.getNrOfSegments();
  if (segments.size() != count) {
    throw std::invalid_argument(
        fmt::format("UrdfArm ({}): with_segments needs {} segments, got {}", impl_->source, count, segments.size()));
  }
  KDL::Chain chain;
  for (unsigned s = 0; s < count; ++s) {
    const KDL::Segment& seg = impl_->chain.getSegment(s);
    const Segment& b = segments[s];
    if (!std::isfinite(b.mass) || b.mass < 0.0 || !b.com.allFinite() || !b.inertia.allFinite()) {
      throw std::invalid_argument(fmt::format("UrdfArm ({}): with_segments: segment {} ({}) has a non-finite or negative inertia",
                                              impl_->source, s, seg.getName()));
    }
    // KDL's RigidBodyInertia takes the COM and the rotational inertia about it.
    const KDL::RotationalInertia about_com(b.inertia(0, 0), b.inertia(1, 1), b.inertia(2, 2), b.inertia(0, 1), b.inertia(0, 2),
                                           b.inertia(1, 2));
    const KDL::RigidBodyInertia inertia(b.mass, KDL::Vector(b.com(0), b.com(1), b.com(2)), about_com);
    chain.addSegment(KDL::Segment(seg.getName(), seg.getJoint(), seg.getFrameToTip(), inertia));
  }
  auto impl = std::make_unique<Impl>(std::move(chain), impl_->joint_names, impl_->source, impl_->gravity, impl_->payload);
  impl->info = impl_->info;
  return std::unique_ptr<UrdfArm>(new UrdfArm(std::move(impl)));
}

}  // namespace fdcmac
