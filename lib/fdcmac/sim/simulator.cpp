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

namespace {

// A schedule of either arm (two-link paths, chain references): from lap 1 in increasing laps,
// every lap the same number of steps; one lap of each, the same every lap it runs, tabulated
// while the run's tables stay within kMaxTabulatedRunSteps and evaluated per step beyond (the
// same values), so a schedule of many entries does not need memory per entry.
// source(entry) is the entry's path or reference, lap_of(source, lap_steps, max_tabulated) its lap.
template <class Model, class Entry, class Source, class LapOf>
SimulationResult simulate_schedule(PlantT<Model>& plant, const std::vector<Entry>& entries, Source source, LapOf lap_of,
                                   ControllerT<Model>& controller, const SimulationOptions& options) {
  if (entries.empty() || entries.front().from_iteration != 1) throw std::invalid_argument("simulate: the first path must start at lap 1");
  const std::int64_t lap_steps = checked_lap_steps(options, source(entries.front()).lap_time());
  std::vector<LapReferenceT<Model>> references;
  references.reserve(entries.size());
  std::int64_t table_budget = LapReferenceT<Model>::kMaxTabulatedRunSteps;
  for (std::size_t i = 0; i < entries.size(); ++i) {
    if (i > 0 && entries[i].from_iteration <= entries[i - 1].from_iteration) {
      throw std::invalid_argument("simulate: scheduled paths must start at increasing laps");
    }
    const double lap_time = source(entries[i]).lap_time();
    if (steps_per_lap(lap_time, options.dt) != lap_steps) {
      throw std::invalid_argument(fmt::format("simulate: the path from lap {} has a lap of {} s, not {} steps like the first",
                                              entries[i].from_iteration, lap_time, lap_steps));
    }
    references.push_back(lap_of(source(entries[i]), lap_steps, table_budget));
    if (references.back().tabulated()) table_budget -= lap_steps;
  }
  std::vector<ScheduledLap<Model>> laps;
  for (std::size_t i = 0; i < entries.size(); ++i) laps.push_back({entries[i].from_iteration, &references[i]});
  return simulate_laps(plant, laps, controller, options, lap_steps);
}

}  // namespace

SimulationResult simulate(Plant& plant, const std::vector<ScheduledPath>& paths, Controller& controller,
                          const SimulationOptions& options) {
  return simulate_schedule(
      plant, paths, [](const ScheduledPath& e) -> const Path& { return *e.path; },
      [&options](const Path& path, std::int64_t lap_steps, std::int64_t max_tabulated) {
        return lap_reference(path, options.dt, lap_steps, max_tabulated);
      },
      controller, options);
}

SimulationResult simulate(PlantT<ArmDynamics>& plant, const JointReferenceSource& task, ControllerT<ArmDynamics>& controller,
                          const SimulationOptions& options) {
  return simulate(plant, std::vector<ScheduledReference>{{1, &task}}, controller, options);
}

SimulationResult simulate(PlantT<ArmDynamics>& plant, const std::vector<ScheduledReference>& references, ControllerT<ArmDynamics>& controller,
                          const SimulationOptions& options) {
  return simulate_schedule(
      plant, references, [](const ScheduledReference& e) -> const JointReferenceSource& { return *e.reference; },
      [&plant, &options](const JointReferenceSource& task, std::int64_t lap_steps, std::int64_t max_tabulated) {
        if (task.joints() != plant.joints()) {
          throw std::invalid_argument(fmt::format("simulate: the task has {} joint references, the arm ({}) has {} joints",
                                                  task.joints(), plant.arm().source(), plant.joints()));
        }
        return lap_reference(task, plant.arm(), options.dt, lap_steps, max_tabulated);
      },
      controller, options);
}

SimulationResult simulate(PlantT<ArmDynamics>& plant, const Path& task, ControllerT<ArmDynamics>& controller, const SimulationOptions& options) {
  if (plant.joints() != 2) {
    throw std::invalid_argument(fmt::format("simulate: a two-link path on an arm ({}) of {} joints", plant.arm().source(), plant.joints()));
  }
  const std::int64_t lap_steps = checked_lap_steps(options, task.lap_time());
  LapReferenceT<ArmDynamics> reference = lap_reference(task, plant.arm(), options.dt, lap_steps);
  return simulate_laps(plant, std::vector<ScheduledLap<ArmDynamics>>{{1, &reference}}, controller, options, lap_steps);
}

}  // namespace fdcmac
