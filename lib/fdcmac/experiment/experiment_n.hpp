// One experiment on an n-joint arm from a robot description (issue 15): the config's
// arm.description (payload at the tool, gravity plant.gravity: a base-frame vector, or a number g
// along the base's −z) becomes a
// PlantN with the plant options (plant.*, per joint), joint_task the reference (lap 12·task.section_time) — or, with task.path, that path
// placed by task.placement (task/cartesian_joint_reference.hpp) —, controller.type's n-joint law
// the controller (its model: the plant's description with the payload, `real`, or
// model.description / arm.description without it, `nominal`); simulate runs it. Same result
// type and files as the two-link experiment (experiment.hpp).
#pragma once

#include <memory>

#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/model/urdf_arm.hpp"
#include "fdcmac/task/cartesian_joint_reference.hpp"

namespace fdcmac {

// The Cartesian reference of a config with arm.description and task.path, on `arm` (the arm's
// kinematics; it must outlive the reference), tabulated at sim.dt. Throws as
// CartesianJointReference's constructor (std::invalid_argument, std::domain_error).
std::unique_ptr<CartesianJointReference> make_cartesian_reference(const ExperimentConfig& config, const ArmDynamics& arm);

// A tabulated Cartesian reference and the arm it keeps a reference to (ExperimentConfig::
// cartesian_reference). Kinematics only: the arm is loaded without gravity.
struct TabulatedCartesianReference {
  std::unique_ptr<UrdfArm> arm;
  std::unique_ptr<CartesianJointReference> reference;
};
// The config's Cartesian reference on its arm (make_cartesian_reference). Throws as it.
std::shared_ptr<const TabulatedCartesianReference> tabulate_cartesian_reference(const ExperimentConfig& config);

ExperimentResult run_experiment_n(const ExperimentConfig& config);

}  // namespace fdcmac
