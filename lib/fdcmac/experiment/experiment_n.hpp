// One experiment on an n-joint arm from a robot description (issue 15): the config's
// arm.description (payload at the tool, gravity plant.gravity along the base's −z) becomes a
// PlantN, joint_task the reference (lap 12·task.section_time), controller.type's n-joint law
// the controller (its model: the plant's description with the payload, `real`, or
// model.description / arm.description without it, `nominal`); simulate_n runs it. Same result
// type and files as the two-link experiment (experiment.hpp).
#pragma once

#include "fdcmac/experiment/experiment.hpp"

namespace fdcmac {

ExperimentResult run_experiment_n(const ExperimentConfig& config);

}  // namespace fdcmac
