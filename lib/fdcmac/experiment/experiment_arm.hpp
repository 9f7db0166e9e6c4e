// ExperimentArm<Model>: what run_experiment<Model> (experiment.hpp) builds on arm model type
// Model before its controller, the same for anyone who times or inspects a run's parts
// (fdcmac-bench run).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <vector>

#include "fdcmac/experiment/cartesian_reference.hpp"
#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/model/arm_perturbation.hpp"
#include "fdcmac/model/arm_reach.hpp"
#include "fdcmac/model/plant.hpp"
#include "fdcmac/model/two_link_dynamics.hpp"
#include "fdcmac/model/urdf_arm.hpp"
#include "fdcmac/task/joint_task.hpp"

namespace fdcmac {

// What a run builds on arm model type Model before its controller, in the order it builds it:
// the arm, the plant with its options and the reference; and what the controller factory and
// the failure bound take from them.
template <class Model>
struct ExperimentArm;

// The thesis's arm: config.plant() (perturbed, if so configured; payload on m2), task.path and
// its schedule.
template <>
struct ExperimentArm<Arm> {
  explicit ExperimentArm(const ExperimentConfig& config)
      : plant(config.plant(), plant_options_as<Vec2>(config.plant_config.options)), paths(make_paths(config)) {}
  const std::vector<ScheduledPath>& reference() const { return paths.schedule; }
  ControllerSettingT<Arm> setting(const ExperimentConfig& config) const { return config.controller_setting(); }
  double reach(const ExperimentConfig& config) const { return arm_reach(TwoLinkDynamics(config.plant())); }

  PlantT<Arm> plant;
  ConfiguredPaths paths;
};

// An arm from arm.description (payload at the tool, gravity plant.gravity), the bytes read
// with the config (read once); its model model.description or the same description. The
// reference: joint_task (lap 12·task.section_time), or task.path (placed in the workspace, or joint
// sinusoids) and its task.path_schedule entries, the ones built when the config was read (a config
// built otherwise builds them here; the payload does not change the kinematics).
template <>
struct ExperimentArm<ArmDynamics> {
  explicit ExperimentArm(const ExperimentConfig& config) : ExperimentArm(config, config.described_arm()) {}
  ExperimentArm(const ExperimentConfig& config, const DescribedArmSetup& described)
      : arm(perturbed_if(config, ArmPerturbation::Target::plant, described.description.load_arm(config.plant_config.gravity_in_base()))),
        nominal(perturbed_if(config, ArmPerturbation::Target::model, described.description.load_model(config.plant_config.gravity_in_base()))),
        plant(arm->with_payload(config.payload), config.plant_config.options),
        cartesian(described.cartesian.given && !described.cartesian_reference ? tabulate_cartesian_reference(config)
                                                                              : described.cartesian_reference) {
    if (!described.cartesian.given) joint_task = std::make_unique<JointTask>(described.description.task(12.0 * config.task.section_time));
    schedule = joint_task ? std::vector<ScheduledReference>{{1, joint_task.get()}} : reference_schedule(*cartesian);
  }
  const std::vector<ScheduledReference>& reference() const { return schedule; }
  ControllerSettingT<ArmDynamics> setting(const ExperimentConfig& config) const {
    return {&plant.arm(), nominal.get(), config.sim.control_period};
  }
  // A prismatic joint's travel counts toward the reach: the larger of |lower| and |upper|.
  double reach(const ExperimentConfig& /*config*/) const {
    std::vector<double> travel;
    for (const UrdfArm::JointLimit& l : arm->joint_limits()) {
      travel.push_back(l.position ? std::max(std::abs(l.lower), std::abs(l.upper)) : std::numeric_limits<double>::infinity());
    }
    return arm_reach(*arm, travel);
  }

  // perturbation: each segment's inertia of the arm (before the payload) or of the controller's model.
  static std::unique_ptr<UrdfArm> perturbed_if(const ExperimentConfig& config, ArmPerturbation::Target target,
                                               std::unique_ptr<UrdfArm> a) {
    return config.perturbation.target == target ? perturbed(std::move(a), config.perturbation) : std::move(a);
  }

  std::unique_ptr<UrdfArm> arm;
  std::unique_ptr<UrdfArm> nominal;
  PlantT<ArmDynamics> plant;
  std::shared_ptr<const TabulatedCartesianReference> cartesian;
  std::unique_ptr<JointTask> joint_task;
  std::vector<ScheduledReference> schedule;  // task.path and its schedule, or joint_task
};

}  // namespace fdcmac
