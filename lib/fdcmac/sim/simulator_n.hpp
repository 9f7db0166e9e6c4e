// Closed-loop simulation of an n-joint arm on a joint-space task (issue 15), with the rules of
// the two-link simulator (SPEC §3, sim/simulator.hpp): RK4 at dt, the controller sampled every
// control_every steps and its torque held, the arm at rest at qd(0), laps back to back, the
// reference of step k of every lap evaluated at k·dt (so every lap sees the same values), every
// step checked for divergence (torque_divergence, state_divergence, the controller's fault),
// a divergence a recorded result. Writes the same tables (sim/recorder.hpp, RecorderN).
#pragma once

#include "fdcmac/control/controller.hpp"
#include "fdcmac/model/plant_n.hpp"
#include "fdcmac/sim/simulator.hpp"
#include "fdcmac/task/joint_reference.hpp"

namespace fdcmac {

// Throws std::invalid_argument as simulate() does, and when the task's and the plant's joint
// counts differ.
SimulationResult simulate_n(const PlantN& plant, const JointReferenceSource& task, ControllerN& controller,
                            const SimulationOptions& options);

}  // namespace fdcmac
