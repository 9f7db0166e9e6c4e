// Closed-loop simulation of the arm on a reference path (SPEC §3; the square of §2, or another
// path of task/, or a schedule of them).
//
// The plant is integrated with classical RK4 at step dt; the controller is sampled every
// control_every steps (Tc = control_every·dt) and its torque held in between (zero-order hold).
// The arm starts at rest exactly at qd(0). Laps (iterations) run back to back without reset.
// Every plant step is checked for divergence (non-finite state, |q̇| or |τ| beyond its bound,
// or a controller fault); a divergence stops the run and is reported in RunStatus — it is a
// result, not an exception. The reference is exact and periodic: one lap of it is tabulated
// once and reused (or, for a lap of very many steps, evaluated per step; lap_reference.hpp), so
// every lap sees bit-identical references.
// The Plant adds what the thesis leaves out (issue 7): the controller sees the measured state
// (sensor noise) and its own commanded τ; the arm gets sat(τ) plus friction and disturbance.
//
// One loop for every arm model type (simulate_laps, model/arm_model.hpp; its body in
// sim/simulator_impl.hpp, instantiated by simulator_two_link.cpp, outside unity batches, and
// simulator_serial.cpp): the two-link arm follows a Path or a schedule of them, a chain a
// JointReferenceSource (issue 15: joint_task or a placed Cartesian path) with the tool reference
// FK(qd); both with every plant option.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>
#include <utility>

#include <fmt/format.h>

#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/plant.hpp"
#include "fdcmac/control/controller.hpp"
#include "fdcmac/sim/lap_reference.hpp"
#include "fdcmac/sim/recorder.hpp"
#include "fdcmac/task/joint_reference.hpp"
#include "fdcmac/task/path.hpp"
#include "fdcmac/io/table.hpp"

namespace fdcmac {

struct SimulationOptions {
  double dt = 1e-3;               // s, plant step
  int control_every = 1;          // plant steps per control period
  int iterations = 50;            // laps
  double max_joint_speed = 50.0;  // rad/s; beyond it the run is declared diverged
  double max_torque = 1e4;        // N·m; likewise
  RecorderOptions recorder;
};

struct RunStatus {
  bool diverged = false;
  int iteration = 0;   // 1-based lap in which it diverged
  double t = 0.0;      // s since start
  std::string reason;

  void stop(int lap, double at, std::string why) {
    diverged = true;
    iteration = lap;
    t = at;
    reason = std::move(why);
  }
};

struct SimulationResult {
  RunStatus status;
  Table iterations;
  Table trace;
  std::int64_t plant_steps = 0;
  std::int64_t control_steps = 0;
};

// One entry of a path schedule: `path` from lap `from_iteration` (1-based) on.
struct ScheduledPath {
  int from_iteration = 1;
  const Path* path = nullptr;
};

// One entry of a chain's reference schedule: `reference` from lap `from_iteration` (1-based) on.
struct ScheduledReference {
  int from_iteration = 1;
  const JointReferenceSource* reference = nullptr;
};

// Throws std::invalid_argument when dt, control_every or iterations are invalid or the lap
// time is not a whole number of plant steps.
SimulationResult simulate(Plant& plant, const Path& task, Controller& controller,
                          const SimulationOptions& options);
// The same with the path switched at given laps (nothing else is reset: the state carries on
// from where the last lap left it, the controller keeps what it learned). The first entry is
// from lap 1; entries in increasing from_iteration; every path's lap the same number of steps
// (the lap is the unit of every per-lap column). Throws std::invalid_argument otherwise.
SimulationResult simulate(Plant& plant, const std::vector<ScheduledPath>& paths, Controller& controller,
                          const SimulationOptions& options);
// The thesis's plant: `arm` with every Plant option off.
SimulationResult simulate(const Arm& arm, const Path& task, Controller& controller,
                          const SimulationOptions& options);
// A chain on a joint-space task; throws std::invalid_argument as above, and when the task's and
// the plant's joint counts differ.
SimulationResult simulate(PlantT<ArmDynamics>& plant, const JointReferenceSource& task, ControllerT<ArmDynamics>& controller,
                          const SimulationOptions& options);
// The same with the reference switched at given laps, as the two-link schedule above (the same
// rules; every reference of the plant's joint count).
SimulationResult simulate(PlantT<ArmDynamics>& plant, const std::vector<ScheduledReference>& references, ControllerT<ArmDynamics>& controller,
                          const SimulationOptions& options);
// A two-link Path on a two-joint chain (e.g. configs/robots/two_link.urdf), compared with the
// closed form: its joint reference, the tool reference FK(qd) on the chain.
SimulationResult simulate(PlantT<ArmDynamics>& plant, const Path& task, ControllerT<ArmDynamics>& controller, const SimulationOptions& options);

// A lap reference and the first (1-based) lap it runs in.
template <class Model>
struct ScheduledLap {
  int from_iteration = 1;
  LapReferenceT<Model>* reference = nullptr;
};
// The loop every simulate() runs: `laps` non-empty, from lap 1 in increasing laps, each of
// `lap_steps` steps (checked by the callers).
template <class Model>
SimulationResult simulate_laps(PlantT<Model>& plant, const std::vector<ScheduledLap<Model>>& laps, ControllerT<Model>& controller,
                               const SimulationOptions& options, std::int64_t lap_steps);
extern template SimulationResult simulate_laps<Arm>(Plant&, const std::vector<ScheduledLap<Arm>>&, Controller&,
                                                    const SimulationOptions&, std::int64_t);
extern template SimulationResult simulate_laps<ArmDynamics>(PlantT<ArmDynamics>&, const std::vector<ScheduledLap<ArmDynamics>>&, ControllerT<ArmDynamics>&,
                                                            const SimulationOptions&, std::int64_t);

// Plant steps in one lap: lap_time/dt, which must be a whole number (to 1e-9 relative).
std::int64_t steps_per_lap(const Path& task, double dt);
std::int64_t steps_per_lap(double lap_time, double dt);

// What every simulator (two-link and n-joint) checks first: control_every, iterations and
// trace_stride ≥ 1 and a whole lap (steps_per_lap); returns the plant steps per lap. Throws
// std::invalid_argument.
std::int64_t checked_lap_steps(const SimulationOptions& options, double lap_time);
// The recorder's options of such a run: the configured ones plus dt, the lap and the laps.
RecorderOptions recorder_options(const SimulationOptions& options, std::int64_t lap_steps);

// The divergence rules of every simulator (two-link and n-joint): why a commanded torque or a
// new plant state ends the run, or nothing if it does not. They run every step, so the common
// answer (nothing) builds no string.
template <class Vec>
std::optional<std::string> torque_divergence(const Vec& tau, const SimulationOptions& options) {
  if (!tau.allFinite()) return std::string("non-finite torque");
  if (tau.cwiseAbs().maxCoeff() > options.max_torque) {
    return fmt::format("|tau| = {:.6g} N·m exceeds sim.max_torque = {} N·m", tau.cwiseAbs().maxCoeff(), options.max_torque);
  }
  return std::nullopt;
}
// Whether torque_divergence or state_divergence has something to say: the per-step test, inline
// (the messages are built only then).
template <class Vec>
bool torque_diverges(const Vec& tau, const SimulationOptions& options) {
  return !tau.allFinite() || tau.cwiseAbs().maxCoeff() > options.max_torque;
}
template <class State, class Rates>
bool state_diverges(const State& x, const Rates& dq, const SimulationOptions& options) {
  return !x.allFinite() || dq.cwiseAbs().maxCoeff() > options.max_joint_speed;
}
// After a control step: the torque's divergence, else the controller's fault, else nothing.
// control_diverges is the per-step test, inline; control_divergence builds the message.
template <class Vec, class Law>
bool control_diverges(const Vec& tau, const Law& controller, const SimulationOptions& options) {
  return torque_diverges(tau, options) || controller.faulted();
}
template <class Vec, class Law>
std::optional<std::string> control_divergence(const Vec& tau, const Law& controller, const SimulationOptions& options) {
  if (torque_diverges(tau, options)) return torque_divergence(tau, options);
  if (!controller.faulted()) return std::nullopt;
  return controller.fault();
}
template <class State, class Rates>
std::optional<std::string> state_divergence(const State& x, const Rates& dq, const SimulationOptions& options) {
  if (!x.allFinite()) return std::string("non-finite plant state");
  if (dq.cwiseAbs().maxCoeff() > options.max_joint_speed) {
    return fmt::format("|dq| = {:.6g} rad/s exceeds sim.max_joint_speed = {} rad/s", dq.cwiseAbs().maxCoeff(), options.max_joint_speed);
  }
  return std::nullopt;
}

}  // namespace fdcmac
