// run_experiment_n (lib/fdcmac/experiment/experiment_n.hpp).
#include "fdcmac/experiment/experiment_n.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "fdcmac/experiment/provenance.hpp"
#include "fdcmac/model/arm_reach.hpp"
#include "fdcmac/model/plant.hpp"
#include "fdcmac/model/urdf_arm.hpp"
#include "fdcmac/sim/simulator.hpp"
#include "fdcmac/task/joint_task.hpp"
#include "fdcmac/task/path_placement_config.hpp"

namespace fdcmac {

std::unique_ptr<JointReferenceSource> make_reference(const ExperimentConfig& config, const ArmDynamics& arm, const PathConfig& path) {
  return make_joint_reference(arm, path, config.task, config.cartesian.placement, config.sim.dt);
}

std::shared_ptr<const TabulatedCartesianReference> tabulate_cartesian_reference(const ExperimentConfig& config) {
  auto t = std::make_shared<TabulatedCartesianReference>();
  t->arm = config.description.load_arm(Eigen::Vector3d::Zero());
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

ExperimentResult run_experiment_n(const ExperimentConfig& config) {
  const auto start = std::chrono::steady_clock::now();
  const std::string started_utc = utc_now_text();
  const DescriptionConfig& d = config.description;
  const Eigen::Vector3d g = config.plant_config.gravity_in_base();
  const std::unique_ptr<UrdfArm> arm = d.load_arm(g);  // the bytes read with the config (read once)
  const std::unique_ptr<UrdfArm> nominal = d.load_model(g);
  PlantN plant(arm->with_payload(config.payload), config.plant_config.options);
  // The reference: joint_task, or task.path (placed in the workspace, or joint sinusoids) and the
  // schedule's entries, on the arm's kinematics (which the payload does not change): the ones
  // built when the config was read (the same without gravity); a config built otherwise builds them here.
  std::shared_ptr<const TabulatedCartesianReference> cartesian = config.cartesian_reference;
  if (config.cartesian.given && !cartesian) cartesian = tabulate_cartesian_reference(config);
  std::unique_ptr<JointTask> joint_task;
  if (!config.cartesian.given) joint_task = std::make_unique<JointTask>(d.task(12.0 * config.task.section_time));
  const std::vector<ScheduledReference> schedule =
      config.cartesian.given ? reference_schedule(*cartesian) : std::vector<ScheduledReference>{{1, joint_task.get()}};
  std::unique_ptr<ControllerN> controller =
      config.controller.make_n(ControllerSettingN{&plant.arm(), nominal.get(), config.sim.control_period});
  ExperimentResult result;
  result.simulation = simulate(plant, schedule, *controller, simulation_options(config));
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
