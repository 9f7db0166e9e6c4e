// The Cartesian reference of an experiment on an arm from a robot description (arm.description
// with task.path): the config's path placed in the arm's workspace by task.placement and
// tabulated at sim.dt (task/cartesian_joint_reference.hpp). Built once when the config is read
// (its load-time check, ExperimentConfig::cartesian_reference) and followed by the run.
#pragma once

#include <memory>

#include "fdcmac/model/arm_dynamics.hpp"
#include "fdcmac/model/urdf_arm.hpp"
#include "fdcmac/task/cartesian_joint_reference.hpp"

namespace fdcmac {

struct ExperimentConfig;  // experiment/experiment_config.hpp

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

}  // namespace fdcmac
