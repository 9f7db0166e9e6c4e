#include "fdcmac/controller_factory.hpp"

#include <stdexcept>

#include "fdcmac/computed_torque.hpp"

namespace fdcmac {

std::unique_ptr<Controller> make_controller(const ExperimentConfig& config) {
  const ControllerConfig& c = config.controller;
  if (c.type == "computed_torque") {
    // "real" (ch. 6.1): the plant's true masses, payload included; "nominal" (ch. 6.2): the model's.
    const Arm model(c.model == "real" ? config.plant() : config.model);
    return std::make_unique<ComputedTorque>(model, ComputedTorqueParams{c.gain, c.feedforward});
  }
  throw std::invalid_argument("make_controller: unknown controller.type '" + c.type + "'");
}

}  // namespace fdcmac
