// Builds the controller an experiment names (controller.type) through the controller registry
// (control/controller_registry.hpp): a new controller is its own control/<name>_config.* plus
// one line in the registry's list.
#pragma once

#include <memory>

#include "fdcmac/control/controller.hpp"
#include "fdcmac/experiment/experiment_config.hpp"

namespace fdcmac {

std::unique_ptr<Controller> make_controller(const ExperimentConfig& config);

}  // namespace fdcmac
