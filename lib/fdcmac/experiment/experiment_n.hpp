// One experiment on an n-joint arm from a robot description (issue 15): the config's
// arm.description (payload at the tool, gravity plant.gravity: a base-frame vector, or a number g
// along the base's −z) becomes a
// PlantN with the plant options (plant.*, per joint), joint_task the reference (lap 12·task.section_time) — or, with task.path, that path
// placed by task.placement (task/cartesian_joint_reference.hpp), or joint sinusoids, each switched
// at its lap by task.path_schedule —, controller.type's n-joint law
// the controller (its model: the plant's description with the payload, `real`, or
// model.description / arm.description without it, `nominal`); simulate runs it. Same result
// type and files as the two-link experiment (experiment.hpp).
#pragma once

#include <memory>
#include <vector>

#include "fdcmac/experiment/experiment.hpp"
#include "fdcmac/model/urdf_arm.hpp"
#include "fdcmac/task/cartesian_joint_reference.hpp"

namespace fdcmac {

// The reference of `path` (task.path or a schedule entry of a config with arm.description) on
// `arm` (the arm's kinematics; it must outlive the reference): placed by task.placement and
// tabulated at sim.dt, or joint sinusoids (make_joint_reference). Throws as it
// (std::invalid_argument, std::domain_error).
std::unique_ptr<JointReferenceSource> make_reference(const ExperimentConfig& config, const ArmDynamics& arm, const PathConfig& path);

// The references built at load (ExperimentConfig::cartesian_reference) and the arm they keep a
// reference to. Kinematics only: the arm is loaded without gravity.
struct TabulatedCartesianReference {
  struct Entry {
    long long from_iteration = 2;
    std::unique_ptr<JointReferenceSource> reference;
  };
  std::unique_ptr<UrdfArm> arm;
  std::unique_ptr<JointReferenceSource> reference;  // task.path
  std::vector<Entry> schedule;                      // the task.path_schedule entries a run reaches (≤ iterations)
};
// The config's references on its arm (make_reference), the schedule's entries up to its last lap.
// Throws as make_reference.
std::shared_ptr<const TabulatedCartesianReference> tabulate_cartesian_reference(const ExperimentConfig& config);
// The schedule simulate() takes (pointing into `tabulated`).
std::vector<ScheduledReference> reference_schedule(const TabulatedCartesianReference& tabulated);

ExperimentResult run_experiment_n(const ExperimentConfig& config);

}  // namespace fdcmac
