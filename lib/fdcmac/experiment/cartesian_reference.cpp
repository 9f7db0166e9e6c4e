#include "fdcmac/experiment/cartesian_reference.hpp"

#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/task/path_placement_config.hpp"

namespace fdcmac {

std::unique_ptr<JointReferenceSource> make_reference(const ExperimentConfig& config, const ArmDynamics& arm, const PathConfig& path) {
  return make_joint_reference(arm, path, config.task, config.described_arm().cartesian.placement, config.sim.dt);
}

std::shared_ptr<const TabulatedCartesianReference> tabulate_cartesian_reference(const ExperimentConfig& config) {
  auto t = std::make_shared<TabulatedCartesianReference>();
  t->arm = config.described_arm().description.load_arm(Eigen::Vector3d::Zero());
  t->reference = make_reference(config, *t->arm, config.path);
  for (const PathScheduleEntry& e : config.path_schedule) {
    if (e.from_iteration > config.iterations) break;  // never reached: neither built nor tabulated
    t->schedule.push_back({e.from_iteration, make_reference(config, *t->arm, e.path)});
  }
  return t;
}

std::vector<ScheduledReference> reference_schedule(const TabulatedCartesianReference& tabulated) {
  std::vector<ScheduledReference> out{{1, tabulated.reference.get()}};
  for (const TabulatedCartesianReference::Entry& e : tabulated.schedule) {
    out.push_back({static_cast<int>(e.from_iteration), e.reference.get()});
  }
  return out;
}

}  // namespace fdcmac
