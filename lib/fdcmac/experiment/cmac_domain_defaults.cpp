// The forward CMAC's input domains on an arm from a description (cmac_domain_defaults.hpp).
#include "fdcmac/experiment/cmac_domain_defaults.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include <fmt/format.h>

#include "fdcmac/experiment/cartesian_reference.hpp"

namespace fdcmac {

std::pair<double, double> described_cmac_domain(const CmacSignal& signal, const JointReferenceSource& reference,
                                                const std::vector<UrdfArm::JointLimit>& limits, double dt) {
  const Eigen::Index j = signal.joint - 1;
  const bool angle = signal.kind == CmacSignalKind::q || signal.kind == CmacSignalKind::qd;
  const bool rate = signal.kind == CmacSignalKind::dq || signal.kind == CmacSignalKind::dqd;
  const double lap = reference.lap_time();
  const auto samples = static_cast<std::int64_t>(std::ceil(lap / dt - 1e-9));
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (std::int64_t k = 0; k < std::max<std::int64_t>(samples, 1); ++k) {
    const JointReferenceT<VecX> r = reference.at(static_cast<double>(k) * dt);
    const double v = angle ? r.q(j) : rate ? r.dq(j) : r.ddq(j);
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  const double margin = angle ? kDomainMarginAngle : rate ? kDomainMarginRate : kDomainMarginAcceleration;
  const double centre = 0.5 * (lo + hi), half = kDomainWiden * 0.5 * (hi - lo) + margin;
  // Never narrower than the default of cmac_signal.hpp (the cells keep at least its width).
  const std::pair<double, double> usual = default_joint_signal_domain(signal, reference.joints());
  std::pair<double, double> d{std::min(centre - half, usual.first), std::max(centre + half, usual.second)};
  const auto joint = static_cast<std::size_t>(j);
  if (angle && joint < limits.size() && limits[joint].position) {
    d.first = std::max(d.first, limits[joint].lower);
    d.second = std::min(d.second, limits[joint].upper);
  }
  return d;
}

void default_cmac_domains(CmacNetworkConfig& network, const JointReferenceSource& reference,
                          const std::vector<UrdfArm::JointLimit>& limits, double dt) {
  for (std::size_t i = 0; i < network.inputs.size(); ++i) {
    if (i < network.domain_given.size() && network.domain_given[i]) continue;
    network.domain[i] = described_cmac_domain(*parse_joint_signal(network.inputs[i]), reference, limits, dt);
  }
}

void default_cmac_domains(ExperimentConfig& config) {
  if (!config.description.given() || config.controller.type_name() != "forward_cmac") return;
  const std::unique_ptr<UrdfArm> arm = config.description.load_arm(Eigen::Vector3d::Zero());
  std::unique_ptr<JointTask> joint_task;
  if (!config.cartesian.given) joint_task = std::make_unique<JointTask>(config.description.task(12.0 * config.task.section_time));  // as the run
  const JointReferenceSource& reference =
      config.cartesian.given ? static_cast<const JointReferenceSource&>(*config.cartesian_reference->reference) : *joint_task;
  ForwardCmacConfig& c = config.controller.get<ForwardCmacConfig>();
  default_cmac_domains(c.cmac_m, reference, arm->joint_limits(), config.sim.dt);
  default_cmac_domains(c.cmac_f, reference, arm->joint_limits(), config.sim.dt);
}

std::optional<std::string> cmac_clamp_warning(const std::string& run, const Table& iterations) {
  const std::size_t column = iterations.column("clamped_inputs");
  if (column == iterations.columns.size()) return std::nullopt;
  std::size_t first = iterations.rows(), laps = 0;
  for (std::size_t k = 0; k < iterations.rows(); ++k) {
    if (iterations.at(k, column) > 0.0) {
      if (laps++ == 0) first = k;
    }
  }
  if (laps == 0) return std::nullopt;
  return fmt::format("warning: {}: lap {} clamped {} CMAC inputs to their domain ({} of {} laps clamped; "
                     "controller.cmac_m.domain and controller.cmac_f.domain set them)",
                     run, first + 1, iterations.at(first, column), laps, iterations.rows());
}

}  // namespace fdcmac
