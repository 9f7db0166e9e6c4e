// The forward CMAC's input domains on an arm from a description (cmac_domain_defaults.hpp).
#include "fdcmac/experiment/cmac_domain_defaults.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <variant>

#include <fmt/format.h>

#include "fdcmac/experiment/cartesian_reference.hpp"
#include "fdcmac/sim/simulator.hpp"
#include "fdcmac/task/joint_task.hpp"

namespace fdcmac {

namespace {

// The range the references span, each over its lap sampled every dt s, per joint: of q, q̇ and
// q̈ (lo, hi), in one pass over each lap for every input.
struct LapRange {
  std::array<VecX, 3> lo, hi;  // q, dq, ddq
};

LapRange lap_range(const std::vector<const JointReferenceSource*>& references, double dt) {
  const Eigen::Index n = references.front()->joints();
  LapRange range;
  for (std::size_t c = 0; c < 3; ++c) {
    range.lo[c] = VecX::Constant(n, std::numeric_limits<double>::infinity());
    range.hi[c] = VecX::Constant(n, -std::numeric_limits<double>::infinity());
  }
  for (const JointReferenceSource* reference : references) {
    const auto samples = static_cast<std::int64_t>(std::ceil(reference->lap_time() / dt - 1e-9));
    for (std::int64_t k = 0; k < std::max<std::int64_t>(samples, 1); ++k) {
      const JointReferenceT<VecX> r = reference->at(static_cast<double>(k) * dt);
      const std::array<const VecX*, 3> v{&r.q, &r.dq, &r.ddq};
      for (std::size_t c = 0; c < 3; ++c) {
        for (Eigen::Index j = 0; j < n; ++j) {
          range.lo[c](j) = std::min(range.lo[c](j), (*v[c])(j));
          range.hi[c](j) = std::max(range.hi[c](j), (*v[c])(j));
        }
      }
    }
  }
  return range;
}

}  // namespace

void default_cmac_domains(CmacNetworkConfig& network, const std::vector<const JointReferenceSource*>& references,
                          const std::vector<UrdfArm::JointLimit>& limits, double dt) {
  std::optional<LapRange> range;  // sampled once, when an input needs it
  for (std::size_t i = 0; i < network.inputs.size(); ++i) {
    if (i < network.domain_given.size() && network.domain_given[i]) continue;
    if (!range) range = lap_range(references, dt);
    const CmacSignal signal = *parse_joint_signal(network.inputs[i]);
    const Eigen::Index j = signal.joint - 1;
    const bool angle = signal.kind == CmacSignalKind::q || signal.kind == CmacSignalKind::qd;
    const bool rate = signal.kind == CmacSignalKind::dq || signal.kind == CmacSignalKind::dqd;
    const std::size_t c = angle ? 0 : rate ? 1 : 2;
    const double lo = range->lo[c](j), hi = range->hi[c](j);
    const double margin = angle ? kDomainMarginAngle : rate ? kDomainMarginRate : kDomainMarginAcceleration;
    const double centre = 0.5 * (lo + hi), half = kDomainWiden * 0.5 * (hi - lo) + margin;
    // Never narrower than the default of cmac_signal.hpp (the cells keep at least its width).
    const std::pair<double, double> usual = default_joint_signal_domain(signal, references.front()->joints());
    std::pair<double, double> d{std::min(centre - half, usual.first), std::max(centre + half, usual.second)};
    const auto joint = static_cast<std::size_t>(j);
    if (angle && joint < limits.size() && limits[joint].position) {
      d.first = std::max(d.first, limits[joint].lower);
      d.second = std::min(d.second, limits[joint].upper);
    }
    network.domain[i] = d;
  }
}

void default_cmac_domains(ExperimentConfig& config) {
  const auto* described = std::get_if<DescribedArmSetup>(&config.arm_setup);
  if (!described || config.controller.type_name() != "forward_cmac") return;
  // The Cartesian reference's arm (kinematics, the same description and chain) has the limits.
  std::unique_ptr<UrdfArm> loaded;
  if (!described->cartesian.given) loaded = described->description.load_arm(Eigen::Vector3d::Zero());
  const UrdfArm& arm = described->cartesian.given ? *described->cartesian_reference->arm : *loaded;
  // The references the run follows: joint_task (as the run builds it), or task.path and every
  // task.path_schedule entry the run reaches, as tabulated at load.
  std::unique_ptr<JointTask> joint_task;
  std::vector<const JointReferenceSource*> references;
  if (!described->cartesian.given) {
    joint_task = std::make_unique<JointTask>(described->description.task(12.0 * config.task.section_time));
    references.push_back(joint_task.get());
  } else {
    for (const ScheduledReference& r : reference_schedule(*described->cartesian_reference)) references.push_back(r.reference);
  }
  ForwardCmacConfig& c = config.controller.get<ForwardCmacConfig>();
  default_cmac_domains(c.cmac_m, references, arm.joint_limits(), config.sim.dt);
  default_cmac_domains(c.cmac_f, references, arm.joint_limits(), config.sim.dt);
}

}  // namespace fdcmac
