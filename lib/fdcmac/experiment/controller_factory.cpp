#include "fdcmac/experiment/controller_factory.hpp"

namespace fdcmac {

std::unique_ptr<Controller> make_controller(const ExperimentConfig& config) {
  return config.controller.make(config.controller_setting());
}

}  // namespace fdcmac
