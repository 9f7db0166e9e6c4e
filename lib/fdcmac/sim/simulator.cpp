#include "fdcmac/sim/simulator.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "fdcmac/sim/lap_reference.hpp"

namespace fdcmac {

std::int64_t steps_per_lap(const Path& task, double dt) { return steps_per_lap(task.lap_time(), dt); }

std::int64_t steps_per_lap(double lap_time, double dt) {
  if (!std::isfinite(dt) || dt <= 0.0) throw std::invalid_argument("simulate: dt must be finite and > 0");
  const double ratio = lap_time / dt;
  const double whole = std::round(ratio);
  if (whole < 1.0 || std::abs(ratio - whole) > 1e-9 * ratio) {
    throw std::invalid_argument(fmt::format(
        "simulate: the lap time {} s is not a whole number of steps of dt = {} s ({} steps)", lap_time, dt, ratio));
  }
  return static_cast<std::int64_t>(whole);
}

std::int64_t checked_lap_steps(const SimulationOptions& options, double lap_time) {
  if (options.control_every < 1) throw std::invalid_argument("simulate: control_every must be >= 1");
  if (options.iterations < 1) throw std::invalid_argument("simulate: iterations must be >= 1");
  if (options.recorder.trace_stride < 1) throw std::invalid_argument("simulate: trace_stride must be >= 1");
  return steps_per_lap(lap_time, options.dt);
}

RecorderOptions recorder_options(const SimulationOptions& options, std::int64_t lap_steps) {
  RecorderOptions recording = options.recorder;
  recording.dt = options.dt;
  recording.lap_steps = lap_steps;
  recording.iterations = options.iterations;
  return recording;
}

SimulationResult simulate(const Arm& arm, const Path& task, Controller& controller,
                          const SimulationOptions& options) {
  Plant plant(arm.params());
  return simulate(plant, task, controller, options);
}

SimulationResult simulate(Plant& plant, const Path& task, Controller& controller,
                          const SimulationOptions& options) {
  return simulate(plant, std::vector<ScheduledPath>{{1, &task}}, controller, options);
}

SimulationResult simulate(Plant& plant, const std::vector<ScheduledPath>& paths, Controller& controller,
                          const SimulationOptions& options) {
  if (paths.empty() || paths.front().from_iteration != 1) throw std::invalid_argument("simulate: the first path must start at lap 1");
  const std::int64_t lap_steps = checked_lap_steps(options, paths.front().path->lap_time());
  const double dt = options.dt;

  // One lap of each path, the same every lap it runs: tabulated while the run's tables stay within
  // kMaxTabulatedRunSteps, evaluated per step beyond (the same values), so a schedule of many
  // entries does not need memory per entry.
  std::vector<LapReference> references;
  references.reserve(paths.size());
  std::int64_t table_budget = LapReference::kMaxTabulatedRunSteps;
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (i > 0 && paths[i].from_iteration <= paths[i - 1].from_iteration) {
      throw std::invalid_argument("simulate: scheduled paths must start at increasing laps");
    }
    if (steps_per_lap(*paths[i].path, dt) != lap_steps) {
      throw std::invalid_argument(fmt::format("simulate: the path from lap {} has a lap of {} s, not {} steps like the first",
                                              paths[i].from_iteration, paths[i].path->lap_time(), lap_steps));
    }
    references.push_back(lap_reference(*paths[i].path, dt, lap_steps, table_budget));
    if (references.back().tabulated()) table_budget -= lap_steps;
  }
  std::vector<ScheduledLap<Arm>> laps;
  for (std::size_t i = 0; i < paths.size(); ++i) laps.push_back({paths[i].from_iteration, &references[i]});
  return simulate_laps(plant, laps, controller, options, lap_steps);
}

SimulationResult simulate(PlantN& plant, const JointReferenceSource& task, ControllerN& controller,
                          const SimulationOptions& options) {
  return simulate(plant, std::vector<ScheduledReference>{{1, &task}}, controller, options);
}

SimulationResult simulate(PlantN& plant, const std::vector<ScheduledReference>& references, ControllerN& controller,
                          const SimulationOptions& options) {
  if (references.empty() || references.front().from_iteration != 1) {
    throw std::invalid_argument("simulate: the first reference must start at lap 1");
  }
  const std::int64_t lap_steps = checked_lap_steps(options, references.front().reference->lap_time());
  // As the two-link schedule: tabulated within kMaxTabulatedRunSteps, evaluated per step beyond.
  std::vector<LapReferenceN> laps_of;
  laps_of.reserve(references.size());
  std::int64_t table_budget = LapReferenceN::kMaxTabulatedRunSteps;
  for (std::size_t i = 0; i < references.size(); ++i) {
    const JointReferenceSource& task = *references[i].reference;
    if (task.joints() != plant.joints()) {
      throw std::invalid_argument(fmt::format("simulate: the task has {} joint references, the arm ({}) has {} joints",
                                              task.joints(), plant.arm().source(), plant.joints()));
    }
    if (i > 0 && references[i].from_iteration <= references[i - 1].from_iteration) {
      throw std::invalid_argument("simulate: scheduled references must start at increasing laps");
    }
    if (steps_per_lap(task.lap_time(), options.dt) != lap_steps) {
      throw std::invalid_argument(fmt::format("simulate: the reference from lap {} has a lap of {} s, not {} steps like the first",
                                              references[i].from_iteration, task.lap_time(), lap_steps));
    }
    laps_of.push_back(lap_reference(task, plant.arm(), options.dt, lap_steps, table_budget));
    if (laps_of.back().tabulated()) table_budget -= lap_steps;
  }
  std::vector<ScheduledLap<ArmDynamics>> laps;
  for (std::size_t i = 0; i < references.size(); ++i) laps.push_back({references[i].from_iteration, &laps_of[i]});
  return simulate_laps(plant, laps, controller, options, lap_steps);
}

SimulationResult simulate(PlantN& plant, const Path& task, ControllerN& controller, const SimulationOptions& options) {
  if (plant.joints() != 2) {
    throw std::invalid_argument(fmt::format("simulate: a two-link path on an arm ({}) of {} joints", plant.arm().source(), plant.joints()));
  }
  const std::int64_t lap_steps = checked_lap_steps(options, task.lap_time());
  LapReferenceN reference = lap_reference(task, plant.arm(), options.dt, lap_steps);
  return simulate_laps(plant, std::vector<ScheduledLap<ArmDynamics>>{{1, &reference}}, controller, options, lap_steps);
}

}  // namespace fdcmac
