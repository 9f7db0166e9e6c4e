// The references of an experiment on an arm from a robot description with task.path: the
// config's path (placed in the arm's workspace by task.placement and tabulated at sim.dt, or joint
// sinusoids) and each task.path_schedule entry the run reaches (task/cartesian_joint_reference.hpp).
// Built once when the config is read (its load-time check, DescribedArmSetup::cartesian_reference)
// and followed by the run; kept per process for the next config with the same inputs.
#pragma once

#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "fdcmac/model/arm_dynamics.hpp"
#include "fdcmac/model/urdf_arm.hpp"
#include "fdcmac/sim/simulator.hpp"
#include "fdcmac/task/cartesian_joint_reference.hpp"
#include "fdcmac/task/path_config.hpp"

namespace fdcmac {

struct ExperimentConfig;  // experiment/experiment_config.hpp

// The reference of `path` (task.path or a schedule entry of a config with arm.description) on
// `arm` (the arm's kinematics; it must outlive the reference): placed by task.placement and
// tabulated at sim.dt, or joint sinusoids (make_joint_reference). Throws as it
// (std::invalid_argument, std::domain_error).
std::unique_ptr<JointReferenceSource> make_reference(const ExperimentConfig& config, const ArmDynamics& arm, const PathConfig& path);

// The references built at load (DescribedArmSetup::cartesian_reference) and the arm they keep a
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
// The per-process cache of the tabulated references: a sweep's runs, replicates and every config
// read again with the same arm and path share one table instead of solving the IK again. The key
// holds every input of the tabulation and of its load-time checks: the arm description's bytes
// and chain selection (not its file name, which only names the arm in messages), sim.dt, the
// square's keys, each path's kind, keys, limits and file bytes, the schedule (its laps and how
// many of its entries the run reaches) and the placement. Equal keys give equal tables (the
// tabulation is deterministic), so a hit is the table a fresh tabulation would build, bit for
// bit. Thread-safe. Bounded: the most recently used kCachedReferences tables, at most
// kCachedSamples samples in all (a larger table is not kept). Only tables that passed their
// checks are kept, so a failing config fails again with its own message.
inline constexpr std::size_t kCachedReferences = 8;
inline constexpr std::size_t kCachedSamples = std::size_t{1} << 18;
std::string tabulation_key(const ExperimentConfig& config);
// The kept table of `config`'s key, or null.
std::shared_ptr<const TabulatedCartesianReference> find_tabulated_reference(const ExperimentConfig& config);
// Keeps `tabulated` (checked, for `config`) and returns it.
std::shared_ptr<const TabulatedCartesianReference> keep_tabulated_reference(const ExperimentConfig& config,
                                                                           std::shared_ptr<const TabulatedCartesianReference> tabulated);

// The schedule simulate() takes (pointing into `tabulated`).
std::vector<ScheduledReference> reference_schedule(const TabulatedCartesianReference& tabulated);

}  // namespace fdcmac
