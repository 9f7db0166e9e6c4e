// `controller.type: ilc` (issue 26, control/ilc.hpp): its config, key declarations and factory,
// one law for the two-link arm and for an arm from a description. docs/ilc.md.
#pragma once

#include "fdcmac/control/controller_registry.hpp"
#include "fdcmac/control/ilc.hpp"
#include "fdcmac/model/types.hpp"

namespace fdcmac {

struct IlcConfig final : ControllerConfigBase<IlcConfig> {
  IlcFeedback feedback = IlcFeedback::computed_torque;
  ModelChoice model = ModelChoice::real;     // the masses of the feedback law's M̂, V̂, Ĝ
  bool feedforward = true;                   // the q̈d term of the feedback law
  double gain = 0.5;                         // computed_torque: Kp = Kv = gain·I
  Vec2 kp = Vec2(100.0, 100.0);              // pd: N·m/rad (two-link)
  Vec2 kv = Vec2(20.0, 20.0);                // pd: N·m·s/rad (two-link)
  Vec2 learning_p = Vec2(0.02, 0.02);        // Γp, N·m/rad (two-link)
  Vec2 learning_d = Vec2(0.3, 0.3);          // Γd, N·m·s/rad (two-link)
  VecX kp_joints, kv_joints, learning_p_joints, learning_d_joints;  // the same keys, one per joint
  double learning_shift = 0.5;               // δ, s: a whole number of control periods
  QFilterKind q_filter = QFilterKind::butterworth;
  double q_half_window = 0.01;               // moving_average: s, a whole number of control periods
  double q_cutoff = 1.0;                     // butterworth: Hz, below the Nyquist frequency 1/(2 Tc)
};

// The controller's parameters from its config, at control period Tc (s).
IlcParams ilc_params(const IlcConfig& c, const VecX& kp, const VecX& kv, const VecX& learning_p, const VecX& learning_d,
                     double control_period);

}  // namespace fdcmac
