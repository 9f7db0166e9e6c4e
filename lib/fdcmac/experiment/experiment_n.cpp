// run_experiment_n (lib/fdcmac/experiment/experiment_n.hpp).
#include "fdcmac/experiment/experiment_n.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "fdcmac/experiment/provenance.hpp"
#include "fdcmac/model/arm_perturbation.hpp"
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

std::shared_ptr<const TabulatedCartesianReference> tabulate_cartesian_reference(const ExperimentConfig& config) {
  auto t = std::make_shared<TabulatedCartesianReference>();
  t->arm = config.description.load_arm(Eigen::Vector3d::Zero());
  t->reference = make_cartesian_reference(config, *t->arm);
  return t;
}

ExperimentResult run_experiment_n(const ExperimentConfig& config) {
  const auto start = std::chrono::steady_clock::now();
  const std::string started_utc = utc_now_text();
  const DescriptionConfig& d = config.description;
  const Eigen::Vector3d g = config.plant_config.gravity_in_base();
  std::unique_ptr<UrdfArm> arm = d.load_arm(g);  // the bytes read with the config (read once)
  std::unique_ptr<UrdfArm> nominal = d.load_model(g);
  // perturbation: each segment's inertia of the controller's model or of the arm (before the payload).
  std::unique_ptr<UrdfArm>& target = config.perturbation.target == ArmPerturbation::Target::plant ? arm : nominal;
  target = perturbed(std::move(target), config.perturbation);
  PlantN plant(arm->with_payload(config.payload), config.plant_config.options);
  // The reference: joint_task, or task.path placed in the workspace (the arm's kinematics,
  // which the payload does not change).
  // The Cartesian reference is the one tabulated when the config was read (its kinematics are
  // the same without gravity); a config built otherwise tabulates it here.
  std::shared_ptr<const TabulatedCartesianReference> cartesian = config.cartesian_reference;
  if (config.cartesian.given && !cartesian) cartesian = tabulate_cartesian_reference(config);
  std::unique_ptr<JointTask> joint_task;
  if (!config.cartesian.given) joint_task = std::make_unique<JointTask>(d.task(12.0 * config.task.section_time));
  const JointReferenceSource& task = config.cartesian.given ? static_cast<const JointReferenceSource&>(*cartesian->reference)
                                                            : *joint_task;
  std::unique_ptr<ControllerN> controller =
      config.controller.make_n(ControllerSettingN{&plant.arm(), nominal.get(), config.sim.control_period});
  ExperimentResult result;
  result.simulation = simulate(plant, task, *controller, simulation_options(config));
  // A prismatic joint's travel counts toward the reach: the larger of |lower| and |upper|.
  std::vector<double> travel;
  for (const UrdfArm::JointLimit& l : arm->joint_limits()) {
    travel.push_back(l.position ? std::max(std::abs(l.lower), std::abs(l.upper)) : std::numeric_limits<double>::infinity());
  }
  result.failure = tracking_failure(result.simulation, fail_error_bound(config.sim.fail_error, arm_reach(*arm, travel)));
  result.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  result.started_utc = started_utc;
  return result;
}

}  // namespace fdcmac
