// Builds the controller an experiment names (controller.type). A new controller is one new
// file plus one line here.
#pragma once

#include <memory>

#include "fdcmac/control/controller.hpp"
#include "fdcmac/experiment/experiment_config.hpp"

namespace fdcmac {

std::unique_ptr<Controller> make_controller(const ExperimentConfig& config);

}  // namespace fdcmac
