// One of a forward CMAC controller's two networks (ForwardCmacT: C_M with n(n+1)/2 outputs, C_F
// with n; two joints: 3 and 2; SPEC §5, §6): the CMAC over its chosen control signals, its activation at the current step, the explicit-Euler
// weight step of eq. 2.5.0.19 with the network's robust modifications, and its per-lap
// statistics and columns. Per output i of the network, with z = [e1; e2]:
//   ŵ ← (1 − Tcβν′) ŵ + φ · Tcβ(ε′ + γ(g − y))  (+ the smoothing increments, if on)
// where ν′ = ν + ν_e‖z‖ (e-modification) and ε′ = ε, both with ε′ = 0 and ν′ = ν inside the
// deadzone ‖z‖ < d0 (robust_update.hpp). The step is prepared first (increments, decay factors,
// smoothing, all from the weights before the step), so the controller can predict the output
// after it (the projection) before applying it. The network reads its inputs from the
// controller's signal vector by index (cmac_signal.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fdcmac/cmac/cmac.hpp"
#include "fdcmac/cmac/robust_update.hpp"
#include "fdcmac/control/cmac_signal.hpp"
#include "fdcmac/control/controller.hpp"
#include "fdcmac/io/column_sink.hpp"

namespace fdcmac {

struct CmacNetworkParams {
  std::vector<CmacSignal> inputs;  // one per CMAC input dimension, in order (cmac_signal.hpp)
  CmacParams cmac;                 // domains and cells per input; outputs set by the controller
  RobustUpdateParams robust;       // e-modification, deadzone, smoothing of this network (off)
};
// A network of the default inputs (default_joint_signal_names), their default domains, 8 cells
// per input, 16 layers and a hashed table of 2^16 rows on an arm of `joints` joints.
CmacNetworkParams default_network_params(int joints);

// β, ν, γ of one network's outputs (entries of Table 4.1's five columns, or their n-joint
// generalization).
struct NetworkGains {
  std::array<double, kCmacMaxOutputs> beta{}, nu{}, gamma{};
};

class CmacNetwork {
 public:
  static constexpr int kMaxOutputs = kCmacMaxOutputs;

  // `which`: "cmac_m" or "cmac_f" (messages, column names); `first_column`: the index of its
  // first output among the controller's columns (0, or C_M's output count, for messages).
  // Throws std::invalid_argument when the network has no inputs, signals and domains differ, or
  // a signal names a joint beyond the arm's `joints`.
  CmacNetwork(const CmacNetworkParams& params, int joints, int outputs, const char* which, int first_column,
              const NetworkGains& gains, double control_period, bool leakage_active_only);
  // The same from the indices of its inputs in the controller's signal vector.
  CmacNetwork(std::vector<int> signal_index, const CmacParams& cmac, const RobustUpdateParams& robust, int outputs,
              const char* which, int first_column, const NetworkGains& gains, double control_period,
              bool leakage_active_only);

  // Throws std::invalid_argument for a robust parameter that is negative or not finite, or a
  // smoothing gain Tc·β·ν_s > ½ (a layer-alternating pattern would flip sign).
  void check_robust() const;

  const char* name() const { return which_; }
  Cmac& cmac() { return net_; }
  const Cmac& cmac() const { return net_; }
  int outputs() const { return outputs_; }

  // This step's activation from the controller's signal vector `all` (cmac_signal.hpp; indexed
  // by the network's signal indices). After share_activation(twin) it is twin's (activated
  // first, every step), which addresses exactly the cells this one would (same inputs and
  // addressing); this network then takes twin's addressing statistics and Σφ².
  void activate_signals(const double* all);
  void share_activation(const CmacNetwork& twin);
  const CmacActivation& activation() const { return twin_ != nullptr ? twin_->own_ : own_; }
  void evaluate(double* y) const { net_.evaluate(activation(), y); }
  // a.evaluate(ya) and b.evaluate(yb), the same values, in one pass over the rows when b uses a's
  // activation (share_activation(a)).
  static void evaluate_pair(const CmacNetwork& a, double* ya, const CmacNetwork& b, double* yb) {
    if (b.twin_ == &a) {
      Cmac::evaluate_pair(a.net_, ya, b.net_, yb, a.own_);
      return;
    }
    a.evaluate(ya);
    b.evaluate(yb);
  }

  // Prepares the weight step from ε, g and y of the network's outputs at ‖z‖; counts the lap's
  // deadzone steps and e-modification. When a decay factor 1 − Tcβν′ would be ≤ 0 the step is
  // not valid: apply() then does nothing and fault() says why.
  void prepare_step(double z_norm, const double* epsilon, const double* g, const double* y);
  // Output j at this input after the prepared step, from its value y_j before it.
  double predicted_output(int j, double y_j) const {
    double next = (1.0 - decay_[j]) * y_j + phi_sq_ * delta_[j];
    if (robust_.smoothing != 0.0) next += per_layer_output_change(activation(), smooth_[j]);
    return next;
  }
  bool step_valid() const { return valid_; }
  void apply();
  // a.apply() then b.apply(), the same weights, with one pass over the rows for both updates when
  // b uses a's activation and both steps are valid.
  static void apply_pair(CmacNetwork& a, CmacNetwork& b);

  bool in_deadzone() const { return in_deadzone_; }
  double emod_nu() const { return emod_nu_; }
  double phi_squared() const { return phi_sq_; }
  const std::optional<std::string>& fault() const { return fault_; }

  // iterations.csv: the lap's counts of the modifications that are on (none in the thesis).
  void lap_columns(ColumnSink& out, double control_steps) const;
  void start_lap();

 private:
  void decay();   // apply()'s leakage of every output
  void smooth();  // apply()'s smoothing increments, if on
  void set_decay_fault(double z_norm);  // out of line: the message is formatted once, if ever
  // prepare_step's increments and decay factors of outputs j < min(kBound, outputs); returns
  // whether every decay factor is < 1. Locals, stored at the end (see prepare_step).
  template <int kBound>
  bool step_coefficients(bool in_deadzone, double emod_nu, const double* epsilon, const double* g, const double* y);
  bool step_coefficients_wide(bool in_deadzone, double emod_nu, const double* epsilon, const double* g, const double* y);

  std::vector<int> signal_index_;  // per input: its index in the controller's signal vector
  bool identity_signals_;          // signal_index_[i] = i for every input
  RobustUpdateParams robust_;
  const char* which_;
  int first_column_;
  int outputs_;
  NetworkGains gains_;
  double tc_;
  bool leakage_active_only_;
  bool leaks_;  // some decay factor can be > 0: a column's Tc·β·ν > 0, or the e-modification on
  bool factors_in_range_;  // every column's Tc·β·ν is in [0, 1): decay_column's check holds without the e-modification
  Cmac net_;
  CmacActivation own_;
  const CmacNetwork* twin_ = nullptr;  // whose activation (and Σφ²) this one uses, if any

  // The prepared step.
  bool in_deadzone_ = false;
  double emod_nu_ = 0.0;
  bool valid_ = true;
  double phi_sq_ = 0.0;
  double delta_[kMaxOutputs] = {}, decay_[kMaxOutputs] = {};
  double smooth_[kMaxOutputs][kCmacMaxLayers];
  std::optional<std::string> fault_;  // the first decay factor ≤ 0

  // This lap.
  std::uint64_t deadzone_steps_lap_ = 0;
  double emod_nu_sum_lap_ = 0.0;
  double smoothing_sq_sum_lap_ = 0.0;
  std::uint64_t smoothing_terms_lap_ = 0;
};

// The per-step members, inline: ForwardCmacT::compute calls them once per control step each.

inline void CmacNetwork::activate_signals(const double* all) {
  if (twin_ != nullptr) {
    net_.adopt_addressing_statistics(twin_->net_);  // it addressed exactly these cells
    return;
  }
  if (identity_signals_) {  // inputs 0 … n − 1 are the vector's first n signals (the default)
    net_.activate(all, own_);
    return;
  }
  // A table look-up per input: no branch per input.
  double x[kCmacMaxInputs];
  const std::size_t n = signal_index_.size();
  for (std::size_t i = 0; i < n; ++i) x[i] = all[signal_index_[i]];
  net_.activate(x, own_);
}

template <int kBound>
inline bool CmacNetwork::step_coefficients(bool in_deadzone, double emod_nu, const double* epsilon, const double* g,
                                           const double* y) {
  const double tc = tc_;
  double delta[kBound] = {}, decay[kBound] = {};
  bool valid = true;  // every decay factor 1 − c > 0
  const int m = outputs_;
  for (int j = 0; j < kBound && j < m; ++j) {
    const double beta = gains_.beta[j];
    const double eps = in_deadzone ? 0.0 : epsilon[j];
    delta[j] = tc * beta * (eps + gains_.gamma[j] * (g[j] - y[j]));
    if (emod_nu == 0.0) {
      decay[j] = tc * beta * gains_.nu[j];  // < 1 (the controller's constructor)
    } else {
      decay[j] = tc * beta * (gains_.nu[j] + emod_nu);
      valid = valid && decay[j] < 1.0;  // NaN fails too
    }
  }
  for (int j = 0; j < kBound && j < m; ++j) {  // entries ≥ m are never read
    delta_[j] = delta[j];
    decay_[j] = decay[j];
  }
  return valid;
}

inline void CmacNetwork::prepare_step(double z_norm, const double* epsilon, const double* g, const double* y) {
  // Locals throughout, stored at the end: the members would alias epsilon, g and y for the
  // compiler, which would then reload every coefficient in the loop.
  const RobustUpdateParams& rb = robust_;
  const bool in_deadzone = z_norm < rb.deadzone;
  const double emod_nu = rb.e_modification != 0.0 && !in_deadzone ? rb.e_modification * z_norm : 0.0;
  deadzone_steps_lap_ += in_deadzone ? 1 : 0;
  emod_nu_sum_lap_ += emod_nu;

  // The two-link networks (≤ 3 outputs) take a loop the compiler unrolls completely, inline;
  // wider ones an out-of-line call.
  const bool valid = outputs_ <= 3 ? step_coefficients<3>(in_deadzone, emod_nu, epsilon, g, y)
                                   : step_coefficients_wide(in_deadzone, emod_nu, epsilon, g, y);
  in_deadzone_ = in_deadzone;
  emod_nu_ = emod_nu;
  valid_ = valid;
  // Fail, not clamp: a clamped factor 0 would silently erase the whole table, and a factor
  // ≤ 0 means ‖z‖ ≥ 1/(Tc·β·ν_e), far outside any run that is still tracking.
  if (!valid_ && !fault_) set_decay_fault(z_norm);
  const CmacActivation& act = activation();
  phi_sq_ = twin_ != nullptr ? twin_->phi_sq_ : net_.phi_squared_norm(act);  // a function of the activation alone

  // Weight smoothing: every increment from the weights before this step.
  if (rb.smoothing != 0.0) {
    double dev[kCmacMaxLayers];
    for (int j = 0; j < outputs_; ++j) {
      smoothing_increments(net_, act, j, tc_ * gains_.beta[j] * rb.smoothing, smooth_[j], dev);
      for (int l = 0; l < act.count; ++l) smoothing_sq_sum_lap_ += dev[l] * dev[l];
      smoothing_terms_lap_ += static_cast<std::uint64_t>(act.count);
    }
  }
}

inline void CmacNetwork::decay() {
  if (!leaks_) return;  // every decay factor is 0 (method 3's C_M)
  const CmacActivation& act = activation();
  const bool proven = emod_nu_ == 0.0 && factors_in_range_;  // then decay_[j] = Tc·β_j·ν_j
  for (int j = 0; j < outputs_; ++j) {
    if (decay_[j] == 0.0) continue;
    if (leakage_active_only_) net_.decay_active(act, j, decay_[j]);
    else if (proven) net_.decay_column_unchecked(j, decay_[j]);
    else net_.decay_column(j, decay_[j]);
  }
}

inline void CmacNetwork::smooth() {
  if (robust_.smoothing == 0.0) return;
  const CmacActivation& act = activation();
  for (int j = 0; j < outputs_; ++j) net_.add_per_layer(act, j, smooth_[j]);
}

inline void CmacNetwork::apply() {
  if (!valid_) return;
  decay();
  net_.update(activation(), delta_);
  smooth();
}

// Each network's decay, update and smoothing in its own order; the two tables are apart, so
// interleaving the networks changes nothing.
inline void CmacNetwork::apply_pair(CmacNetwork& a, CmacNetwork& b) {
  if (b.twin_ != &a || !a.valid_ || !b.valid_) {
    a.apply();
    b.apply();
    return;
  }
  a.decay();
  b.decay();
  Cmac::update_pair(a.net_, a.delta_, b.net_, b.delta_, a.own_);
  a.smooth();
  b.smooth();
}

}  // namespace fdcmac
