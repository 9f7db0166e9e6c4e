#include "fdcmac/sim/simulator.hpp"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <fmt/format.h>

#include "fdcmac/model/arm_kinematics.hpp"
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

  // One lap of each path, the same every lap it runs.
  std::vector<LapReference> references;
  references.reserve(paths.size());
  for (std::size_t i = 0; i < paths.size(); ++i) {
    if (i > 0 && paths[i].from_iteration <= paths[i - 1].from_iteration) {
      throw std::invalid_argument("simulate: scheduled paths must start at increasing laps");
    }
    if (steps_per_lap(*paths[i].path, dt) != lap_steps) {
      throw std::invalid_argument(fmt::format("simulate: the path from lap {} has a lap of {} s, not {} steps like the first",
                                              paths[i].from_iteration, paths[i].path->lap_time(), lap_steps));
    }
    references.emplace_back(*paths[i].path, dt, lap_steps);
  }
  std::size_t active = 0;
  LapReference* current = &references[0];

  Recorder recorder(plant, controller, recorder_options(options, lap_steps));
  SimulationResult result;
  RunStatus& status = result.status;

  Vec4 x;
  x << current->joint(0).q, Vec2::Zero();  // at rest at qd(0) (SPEC §2)
  Vec2 tau = Vec2::Zero();          // commanded, held over the control period
  Vec2 tau_applied = Vec2::Zero();  // what the actuators deliver: sat(τ)
  const ArmParams& geometry = plant.arm().params();
  const bool disturbed = plant.options().disturbance.enabled();

  std::int64_t step = 0;
  int since_control = 0;  // step mod control_every, counted (a 64-bit division per step costs ~10 ns)
  for (int lap = 1; lap <= options.iterations && !status.diverged; ++lap) {
    while (active + 1 < paths.size() && paths[active + 1].from_iteration <= lap) current = &references[++active];
    recorder.begin_lap(lap);
    for (std::int64_t k = 0; k < lap_steps; ++k, ++step) {
      const double t = static_cast<double>(step) * dt;
      const JointReference& r = current->joint(k);
      const Vec2 q = x.head<2>();
      const Vec2 dq = x.tail<2>();
      const bool control_step = since_control == 0;
      if (++since_control == options.control_every) since_control = 0;
      plant.set_lap_phase(lap, k, lap_steps);
      if (control_step) {
        ControlInput in{t, q, dq, r};
        plant.measure(q, dq, in.q, in.dq);
        tau = controller.compute(in);
        tau_applied = plant.saturate(tau);
        ++result.control_steps;
        if (std::string why = control_divergence(tau, controller, options); !why.empty()) {
          status.stop(lap, t, std::move(why));
          break;
        }
      }
      StepSample s;
      s.t = t;
      s.q = q;
      s.dq = dq;
      s.ref = &r;
      s.p_des = &current->cartesian(k).p;
      s.tau = tau;
      s.tau_applied = tau_applied;
      if (disturbed) s.disturbance = plant.disturbance(t);
      s.p = forward_kinematics(geometry, q);
      recorder.sample(s, k, control_step);

      x = plant.step(t, x, dt, tau_applied);
      ++result.plant_steps;
      if (std::string why = state_divergence(x, x.tail<2>(), options); !why.empty()) {
        status.stop(lap, t + dt, std::move(why));
        break;
      }
    }
    recorder.end_lap();  // a diverged lap keeps its partial row; `samples` says how much it holds
  }
  result.iterations = std::move(recorder.iterations());
  result.trace = std::move(recorder.trace());
  return result;
}

}  // namespace fdcmac
