// simulate_n (lib/fdcmac/sim/simulator_n.hpp).
#include "fdcmac/sim/simulator_n.hpp"

#include <stdexcept>
#include <string>
#include <utility>

#include <fmt/format.h>

#include "fdcmac/sim/recorder.hpp"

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
  RecorderN recorder(plant, controller, recorder_options(options, lap_steps));
  SimulationResult result;
  RunStatus& status = result.status;

  VecX x = VecX::Zero(2 * n);
  x.head(n) = task.at(0.0).q;  // at rest at qd(0)
  VecX tau = VecX::Zero(n);
  std::int64_t step = 0;
  int since_control = 0;
  // Reused every step (same sizes: assignments do not allocate).
  StepSampleN s;
  s.q = s.dq = VecX::Zero(n);
  Eigen::Vector3d p_des;
  s.p_des = &p_des;
  ControlInputN in;
  in.q = in.dq = VecX::Zero(n);
  for (int lap = 1; lap <= options.iterations && !status.diverged; ++lap) {
    recorder.begin_lap(lap);
    for (std::int64_t k = 0; k < lap_steps; ++k, ++step) {
      const double t = static_cast<double>(step) * dt;
      const JointReferenceN r = task.at(static_cast<double>(k) * dt);  // the same every lap
      const bool control_step = since_control == 0;
      if (++since_control == options.control_every) since_control = 0;
      s.t = t;
      s.q = x.head(n);
      s.dq = x.tail(n);
      s.ref = &r;
      if (control_step) {
        in.t = t;
        in.q = s.q;
        in.dq = s.dq;
        in.ref = r;
        tau = controller.compute(in);
        ++result.control_steps;
        if (std::string why = control_divergence(tau, controller, options); !why.empty()) {
          status.stop(lap, t, std::move(why));
          break;
        }
      }
      s.tau = tau;
      s.p = plant.arm().tool_position(s.q);
      p_des = plant.arm().tool_position(r.q);
      recorder.sample(s, k, control_step);

      plant.step_in_place(x, dt, tau);
      ++result.plant_steps;
      if (std::string why = state_divergence(x, x.tail(n), options); !why.empty()) {
        status.stop(lap, t + dt, std::move(why));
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
