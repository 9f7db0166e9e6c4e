#include "fdcmac/control/ilc_config.hpp"

#include <cmath>

#include <fmt/format.h>

#include "fdcmac/control/joint_gain_key.hpp"

namespace fdcmac {
namespace {

// s / Tc when it is a whole number (to 1e-9 of a period), else −1.
long long whole_periods(double seconds, double control_period) {
  const double n = seconds / control_period;
  const double r = std::round(n);
  return std::abs(n - r) <= 1e-9 * std::max(1.0, r) ? static_cast<long long>(r) : -1;
}

// The law owns its model through a pointer on every arm.
std::unique_ptr<const Arm> owned_model(Arm arm) { return std::make_unique<const Arm>(std::move(arm)); }
std::unique_ptr<const ArmDynamics> owned_model(std::unique_ptr<ArmDynamics> arm) { return arm; }

template <class Model>
std::unique_ptr<ControllerT<Model>> make(const IlcConfig& c, const ControllerSettingT<Model>& s) {
  const IlcParams p = ilc_params(c, VecX(joint_gain<Model>(c.kp, c.kp_joints)), VecX(joint_gain<Model>(c.kv, c.kv_joints)),
                                 VecX(joint_gain<Model>(c.learning_p, c.learning_p_joints)),
                                 VecX(joint_gain<Model>(c.learning_d, c.learning_d_joints)), s.control_period);
  return std::make_unique<IlcControllerT<Model>>(owned_model(controller_model(c.model, s)), p);
}

// Cross-key rules of the selected type: the shift and window in whole control periods, the
// cutoff below Nyquist, no key of the filter not chosen.
void check(MapReader& r, const IlcConfig& c, double control_period, bool active) {
  if (!active) return;
  if (whole_periods(c.learning_shift, control_period) < 0) {
    r.fail("learning_shift", fmt::format("expected a whole number of control periods ({} s), got {} s", number_text(control_period),
                                         number_text(c.learning_shift)));
  }
  const char* other = c.q_filter == QFilterKind::butterworth ? "q_half_window" : c.q_filter == QFilterKind::moving_average ? "q_cutoff" : nullptr;
  for (const char* key : {"q_half_window", "q_cutoff"}) {
    const bool unused = c.q_filter == QFilterKind::none || (other != nullptr && std::string(key) == other);
    if (unused && r.has(key)) {
      r.fail(key, fmt::format("expected no `{}` with q_filter `{}`", key,
                              c.q_filter == QFilterKind::none ? "none" : c.q_filter == QFilterKind::butterworth ? "butterworth" : "moving_average"));
    }
  }
  if (c.q_filter == QFilterKind::moving_average && whole_periods(c.q_half_window, control_period) < 0) {
    r.fail("q_half_window", fmt::format("expected a whole number of control periods ({} s), got {} s", number_text(control_period),
                                        number_text(c.q_half_window)));
  }
  if (c.q_filter == QFilterKind::butterworth && !(c.q_cutoff < 0.5 / control_period)) {
    r.fail("q_cutoff", fmt::format("expected a cutoff below the Nyquist frequency 1/(2 Tc) = {} Hz, got {} Hz",
                                   number_text(0.5 / control_period), number_text(c.q_cutoff)));
  }
}

void declare(ConfigSection<IlcConfig>& s) {
  using C = IlcConfig;
  s.choice("feedback", &C::feedback, {{"computed_torque", IlcFeedback::computed_torque}, {"pd", IlcFeedback::pd}},
           {"ilc's feedback law: `computed_torque` (τ = M̂(q̈d − Kv e2 − Kp e1) + V̂ + Ĝ, Kp = Kv = `gain`·I) or `pd` "
            "(τ = −Kp e1 − Kv e2 + M̂ q̈d + Ĝ, `kp`, `kv`)"});
  declare_model_key(s, &C::model, "Used for the feedback law's M̂, V̂, Ĝ.");
  s.boolean("feedforward", &C::feedforward, {"include q̈d in the feedback law"});
  s.number("gain", &C::gain, NumberRange::positive(), {"Kp = Kv = gain·I", "1/s², 1/s"});
  declare_joint_gain(s, "kp", &C::kp, &C::kp_joints, NumberRange::positive(),
                     {"Kp, a number (every joint) or a list of one per joint (diagonal): `[k1, k2]` on the two-link arm",
                      "N·m/rad"})
      .when([](const C& c) { return c.feedback == IlcFeedback::pd; });
  declare_joint_gain(s, "kv", &C::kv, &C::kv_joints, NumberRange::positive(), {"Kv, likewise", "N·m·s/rad"})
      .when([](const C& c) { return c.feedback == IlcFeedback::pd; });
  declare_joint_gain(s, "learning_p", &C::learning_p, &C::learning_p_joints, NumberRange::non_negative(),
                     {"ilc's P-type learning gain Γp on ε = qd − q, a number or a list of one per joint; 0 = none", "N·m/rad"});
  declare_joint_gain(s, "learning_d", &C::learning_d, &C::learning_d_joints, NumberRange::non_negative(),
                     {"ilc's D-type learning gain Γd on ε̇ = q̇d − q̇, likewise", "N·m·s/rad"});
  s.number("learning_shift", &C::learning_shift, NumberRange::non_negative(),
           {"ilc's time shift δ: u_{k+1}(t) learns from ε_k(t + δ)", "s"})
      .note("a whole number of control periods");
  s.choice("q_filter", &C::q_filter,
           {{"butterworth", QFilterKind::butterworth}, {"moving_average", QFilterKind::moving_average}, {"none", QFilterKind::none}},
           {"ilc's zero-phase Q-filter over the stored lap (periodic): a 2nd-order Butterworth run forward and backward, a "
            "centred moving average, or none"});
  s.number("q_cutoff", &C::q_cutoff, NumberRange::positive(), {"cutoff of the Butterworth Q-filter (q_filter: butterworth)", "Hz"})
      .note("below 1/(2 Tc)")
      .when([](const C& c) { return c.q_filter == QFilterKind::butterworth; });
  s.number("q_half_window", &C::q_half_window, NumberRange::non_negative(),
           {"half-width of the moving-average Q-filter (q_filter: moving_average): it averages over t ± q_half_window", "s"})
      .note("a whole number of control periods")
      .when([](const C& c) { return c.q_filter == QFilterKind::moving_average; });
}

}  // namespace

IlcParams ilc_params(const IlcConfig& c, const VecX& kp, const VecX& kv, const VecX& learning_p, const VecX& learning_d,
                     double control_period) {
  IlcParams p;
  p.feedback = c.feedback;
  p.gain = c.gain;
  p.kp = kp;
  p.kv = kv;
  p.feedforward = c.feedforward;
  p.learning_p = learning_p;
  p.learning_d = learning_d;
  p.shift_steps = static_cast<int>(std::max(0LL, whole_periods(c.learning_shift, control_period)));
  p.q_filter.kind = c.q_filter;
  if (c.q_filter == QFilterKind::moving_average) p.q_filter.half_window = static_cast<int>(whole_periods(c.q_half_window, control_period));
  if (c.q_filter == QFilterKind::butterworth) p.q_filter.cutoff = c.q_cutoff * control_period;
  return p;
}

ControllerEntry ilc_controller() {
  return controller_entry<IlcConfig>(
      "Iterative learning control: the feedback law `feedback` names plus a per-lap feed-forward "
      "u_{k+1}(t) = Q[u_k(t) + Γp ε_k(t + δ) + Γd ε̇_k(t + δ)], ε = qd − q, with a zero-phase Q-filter over the stored lap. "
      "lib/fdcmac/control/ilc.hpp, docs/ilc.md (the keys, and the convergence condition the gains must meet).",
      &declare, &check, &make<Arm>, &make<ArmDynamics>);
}

}  // namespace fdcmac
