#include "fdcmac/experiment/cartesian_reference.hpp"

#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/task/path_placement_config.hpp"

namespace fdcmac {

std::unique_ptr<CartesianJointReference> make_cartesian_reference(const ExperimentConfig& config, const ArmDynamics& arm) {
  return std::make_unique<CartesianJointReference>(arm, make_plane_path(config.path, config.task), config.cartesian.placement,
                                                   config.path.limits, config.sim.dt);
}

std::shared_ptr<const TabulatedCartesianReference> tabulate_cartesian_reference(const ExperimentConfig& config) {
  auto t = std::make_shared<TabulatedCartesianReference>();
  t->arm = config.description.load_arm(Eigen::Vector3d::Zero());
  t->reference = make_cartesian_reference(config, *t->arm);
  return t;
}

}  // namespace fdcmac
