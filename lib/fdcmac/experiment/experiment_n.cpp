// run_experiment_n (lib/fdcmac/experiment/experiment_n.hpp).
#include "fdcmac/experiment/experiment_n.hpp"

#include <chrono>

#include "fdcmac/experiment/provenance.hpp"
#include "fdcmac/model/arm_reach.hpp"
#include "fdcmac/model/plant.hpp"
#include "fdcmac/model/urdf_arm.hpp"
#include "fdcmac/sim/simulator.hpp"
#include "fdcmac/task/path_placement_config.hpp"

namespace fdcmac {

std::unique_ptr<CartesianJointReference> make_cartesian_reference(const ExperimentConfig& config, const ArmDynamics& arm) {
  return std::make_unique<CartesianJointReference>(arm, make_plane_path(config.path, config.task), config.cartesian.placement,
                                                   config.path.limits, config.sim.dt);
}

ExperimentResult run_experiment_n(const ExperimentConfig& config) {
  const auto start = std::chrono::steady_clock::now();
  const std::string started_utc = utc_now_text();
  const DescriptionConfig& d = config.description;
  const Eigen::Vector3d g = config.plant_config.gravity_in_base();
  const std::unique_ptr<UrdfArm> arm = d.load_arm(g);  // the bytes read with the config (read once)
  const std::unique_ptr<UrdfArm> nominal = d.load_model(g);
  PlantN plant(arm->with_payload(config.payload), config.plant_config.options);
  // The reference: joint_task, or task.path placed in the workspace (the arm's kinematics,
  // which the payload does not change).
  std::unique_ptr<JointReferenceSource> task;
  if (config.cartesian.given) {
    task = make_cartesian_reference(config, *arm);
  } else {
    task = std::make_unique<JointTask>(d.task(12.0 * config.task.section_time));
  }
  std::unique_ptr<ControllerN> controller =
      config.controller.make_n(ControllerSettingN{&plant.arm(), nominal.get(), config.sim.control_period});
  ExperimentResult result;
  result.simulation = simulate(plant, *task, *controller, simulation_options(config));
  result.failure = tracking_failure(result.simulation, fail_error_bound(config.sim.fail_error, arm_reach(*arm)));
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.started_utc = started_utc;
  return result;
}

}  // namespace fdcmac
