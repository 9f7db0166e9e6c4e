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
#include "fdcmac/task/cartesian_joint_reference.hpp"

namespace fdcmac {

// The Cartesian reference of a config with arm.description and task.path, on `arm` (the arm's
// kinematics; it must outlive the reference), tabulated at sim.dt. Throws as
// CartesianJointReference's constructor (std::invalid_argument, std::domain_error).
std::unique_ptr<CartesianJointReference> make_cartesian_reference(const ExperimentConfig& config, const ArmDynamics& arm);

ExperimentResult run_experiment_n(const ExperimentConfig& config);

}  // namespace fdcmac
