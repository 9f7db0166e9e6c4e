#include "fdcmac/experiment/controller_factory.hpp"

#include <stdexcept>

#include "fdcmac/control/adaptive_computed_torque.hpp"
#include "fdcmac/control/computed_torque.hpp"
#include "fdcmac/control/forward_cmac.hpp"
#include "fdcmac/control/pd_controller.hpp"
#include "fdcmac/control/slotine_li.hpp"

namespace fdcmac {

std::unique_ptr<Controller> make_controller(const ExperimentConfig& config) {
  const ControllerConfig& c = config.controller;
  if (c.type == "computed_torque") {
    // "real" (ch. 6.1): the plant's true masses, payload included; "nominal" (ch. 6.2): the model's.
    const Arm model(c.model == "real" ? config.plant() : config.model);
    return std::make_unique<ComputedTorque>(model, ComputedTorqueParams{c.gain, c.feedforward});
  }
  if (c.type == "forward_cmac") {
    // The model estimate g: nominal masses (ch. 6.2, [E6]) or the plant's ("real", ch. 6.1).
    const Arm model(c.model == "real" ? config.plant() : config.model);
    ForwardCmacParams p;
    p.G1 = c.g1;
    p.G2 = c.g2;
    p.alpha = c.alpha;
    p.lyapunov_q = c.lyapunov_q;
    p.gains.beta = c.beta;
    p.gains.nu = c.nu;
    p.gains.gamma = c.gamma;
    p.pd_floor = c.pd_floor;
    p.leakage_active_only = c.leakage == "active";
    p.cmac_f_model_prior = c.cmac_f_prior == "model";
    p.feedforward = c.feedforward;
    p.control_period = config.sim.control_period;
    auto network = [](const CmacNetworkConfig& n, int outputs) {
      CmacNetworkParams net;
      for (const auto& name : n.inputs) {
        CmacSignal s{};
        if (!signal_from_name(name, s)) throw std::invalid_argument("make_controller: unknown CMAC input '" + name + "'");
        net.inputs.push_back(s);
      }
      net.cmac = to_cmac_params(n, outputs);
      net.robust = RobustUpdateParams{n.e_modification, n.deadzone, n.smoothing};
      return net;
    };
    p.cmac_m = network(c.cmac_m, 3);
    p.cmac_f = network(c.cmac_f, 2);
    return std::make_unique<ForwardCmac>(model, p);
  }
  // Baselines: M̂ (pd) or θ̂(0) (slotine_li, adaptive_ct) from the same "real" | "nominal" model.
  if (c.type == "pd") {
    const Arm model(c.model == "real" ? config.plant() : config.model);
    return std::make_unique<PdController>(model, PdParams{c.kp, c.kv, c.feedforward});
  }
  if (c.type == "slotine_li") {
    const Arm model(c.model == "real" ? config.plant() : config.model);
    return std::make_unique<SlotineLi>(
        model, SlotineLiParams{c.lambda, c.kd, c.adaptation, c.param_floor, config.sim.control_period});
  }
  if (c.type == "adaptive_ct") {
    const Arm model(c.model == "real" ? config.plant() : config.model);
    return std::make_unique<AdaptiveComputedTorque>(
        model, AdaptiveComputedTorqueParams{c.gain, c.psi, c.feedforward, c.adaptation, c.param_floor,
                                            config.sim.control_period});
  }
  throw std::invalid_argument("make_controller: unknown controller.type '" + c.type + "'");
}

}  // namespace fdcmac
