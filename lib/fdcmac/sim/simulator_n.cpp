// simulate_n (lib/fdcmac/sim/simulator_n.hpp).
#include "fdcmac/sim/simulator_n.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "fdcmac/sim/recorder_n.hpp"

namespace fdcmac {

SimulationResult simulate_n(const PlantN& plant, const JointReferenceSource& task, ControllerN& controller,
                            const SimulationOptions& options) {
  const int n = plant.joints();
  if (task.joints() != n) {
    throw std::invalid_argument(fmt::format("simulate: the task has {} joint references, the arm ({}) has {} joints",
                                            task.joints(), plant.arm().source(), n));
  }
  const std::int64_t lap_steps = checked_lap_steps(options, task.lap_time());
  const double dt = options.dt;
  RecorderN recorder(n, controller, recorder_options(options, lap_steps));
  SimulationResult result;
  RunStatus& status = result.status;
  auto diverge = [&](int lap, double t, std::string reason) {
    status.diverged = true;
    status.iteration = lap;
    status.t = t;
    status.reason = std::move(reason);
  };

  VecX x = VecX::Zero(2 * n);
  x.head(n) = task.at(0.0).q;  // at rest at qd(0)
  VecX tau = VecX::Zero(n);
  std::int64_t step = 0;
  int since_control = 0;
  for (int lap = 1; lap <= options.iterations && !status.diverged; ++lap) {
    recorder.begin_lap(lap);
    for (std::int64_t k = 0; k < lap_steps; ++k, ++step) {
      const double t = static_cast<double>(step) * dt;
      const JointReferenceN r = task.at(static_cast<double>(k) * dt);  // the same every lap
      const bool control_step = since_control == 0;
      if (++since_control == options.control_every) since_control = 0;
      StepSampleN s;
      s.t = t;
      s.q = x.head(n);
      s.dq = x.tail(n);
      s.ref = &r;
      if (control_step) {
        tau = controller.compute(ControlInputN{t, s.q, s.dq, r});
        ++result.control_steps;
        if (std::string why = torque_divergence(tau, options); !why.empty()) {
          diverge(lap, t, std::move(why));
        } else if (auto fault = controller.fault()) {
          diverge(lap, t, *fault);
        }
        if (status.diverged) break;
      }
      s.tau = tau;
      s.p = plant.arm().tool_pose(s.q).translation();
      s.p_des = plant.arm().tool_pose(r.q).translation();
      recorder.sample(s, k);

      x = plant.step(x, dt, tau);
      ++result.plant_steps;
      if (std::string why = state_divergence(x, x.tail(n), options); !why.empty()) {
        diverge(lap, t + dt, std::move(why));
        break;
      }
    }
    recorder.end_lap();
  }
  result.iterations = std::move(recorder.iterations());
  result.trace = std::move(recorder.trace());
  return result;
}

}  // namespace fdcmac
