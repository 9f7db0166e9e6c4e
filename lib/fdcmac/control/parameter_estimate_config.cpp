#include "fdcmac/control/parameter_estimate_config.hpp"

namespace fdcmac {

void refuse_other_arm_kind_adaptation_keys(MapReader& r, bool described, bool active) {
  if (!active) return;
  if (described) {
    for (const char* key : {"adaptation", "param_floor"}) {
      if (r.has(key)) {
        r.fail(key, fmt::format("expected no `{}` with arm.description: it is the closed-form two-link law's (p1 … p5); on an "
                                "arm from a description Γ is `link_adaptation` and there is no projection box", key));
      }
    }
  } else if (r.has("link_adaptation")) {
    r.fail("link_adaptation", "expected no `link_adaptation` on the closed-form two-link arm: it is the Γ of the law on an arm "
                              "from arm.description (per segment); the two-link law's Γ is `adaptation`");
  }
}

ParameterAdaptationT<Arm> parameter_adaptation(const ParameterEstimateConfig& c, const ClosedFormRegressor& /*y*/, double control_period) {
  return {c.adaptation, c.param_floor, control_period};
}

ParameterAdaptationT<ArmDynamics> parameter_adaptation(const ParameterEstimateConfig& c, const ChainRegressor& y, double control_period) {
  return {chain_gains(y, c.link_adaptation), control_period};
}

}  // namespace fdcmac
