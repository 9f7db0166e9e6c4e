// One of ForwardCmac's two networks (C_M with 3 outputs, C_F with 2; SPEC §5, §6): the CMAC
// over its chosen control signals, its activation at the current step, the explicit-Euler
// weight step of eq. 2.5.0.19 with the network's robust modifications, and its per-lap
// statistics and columns. Per output i of the network, with z = [e1; e2]:
//   ŵ ← (1 − Tcβν′) ŵ + φ · Tcβ(ε′ + γ(g − y))  (+ the smoothing increments, if on)
// where ν′ = ν + ν_e‖z‖ (e-modification) and ε′ = ε, both with ε′ = 0 and ν′ = ν inside the
// deadzone ‖z‖ < d0 (robust_update.hpp). The step is prepared first (increments, decay factors,
// smoothing, all from the weights before the step), so the controller can predict the output
// after it (the projection) before applying it.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fdcmac/cmac/cmac.hpp"
#include "fdcmac/cmac/robust_update.hpp"
#include "fdcmac/control/controller.hpp"
#include "fdcmac/io/column_sink.hpp"

namespace fdcmac {

// The signals a CMAC can take as inputs (ch. 7.1).
enum class CmacSignal { q1, q2, dq1, dq2, q1d, q2d, dq1d, dq2d, ddq1d, ddq2d };
inline constexpr int kCmacSignalCount = 10;
const char* signal_name(CmacSignal s);
// The signal with this config name; returns false when there is none.
bool signal_from_name(const std::string& name, CmacSignal& out);
const std::vector<std::string>& all_signal_names();
// SPEC §5 default domain of a signal: q1, q1d ∈ [0, π]; q2, q2d ∈ [−π, 0]; rates ∈ [−1, 1].
std::pair<double, double> default_signal_domain(CmacSignal s);
double signal_value(CmacSignal s, const ControlInput& in);

struct CmacNetworkParams {
  std::vector<CmacSignal> inputs;  // one per CMAC input dimension, in order
  CmacParams cmac;                 // domains and cells per input; outputs set by the controller
  RobustUpdateParams robust;       // e-modification, deadzone, smoothing of this network (off)
};

// β, ν, γ of one network's outputs (entries of Table 4.1's five columns).
struct NetworkGains {
  std::array<double, 3> beta{}, nu{}, gamma{};
};

class CmacNetwork {
 public:
  static constexpr int kMaxOutputs = 3;

  // `which`: "cmac_m" or "cmac_f" (messages, column names); `first_column`: the index of its
  // first output among the controller's five (0 or 3, for messages). Throws
  // std::invalid_argument when the network has no inputs or signals and domains differ.
  CmacNetwork(const CmacNetworkParams& params, int outputs, const char* which, int first_column,
              const NetworkGains& gains, double control_period, bool leakage_active_only);

  // Throws std::invalid_argument for a robust parameter that is negative or not finite, or a
  // smoothing gain Tc·β·ν_s > ½ (a layer-alternating pattern would flip sign).
  void check_robust() const;

  const char* name() const { return which_; }
  const CmacNetworkParams& params() const { return params_; }
  Cmac& cmac() { return net_; }
  const Cmac& cmac() const { return net_; }
  int outputs() const { return outputs_; }

  // This step's activation at `in`. After share_activation(twin) it is twin's (activated
  // first, every step), which addresses exactly the cells this one would (same inputs and
  // addressing); this network then takes twin's addressing statistics and Σφ².
  void activate(const ControlInput& in);
  void share_activation(const CmacNetwork& twin);
  const CmacActivation& activation() const { return twin_ != nullptr ? twin_->own_ : own_; }
  void evaluate(double* y) const { net_.evaluate(activation(), y); }

  // Prepares the weight step from ε, g and y of the network's outputs at ‖z‖; counts the lap's
  // deadzone steps and e-modification. When a decay factor 1 − Tcβν′ would be ≤ 0 the step is
  // not valid: apply() then does nothing and fault() says why.
  void prepare_step(double z_norm, const double* epsilon, const double* g, const double* y);
  // Output j at this input after the prepared step, from its value y_j before it.
  double predicted_output(int j, double y_j) const {
    double next = (1.0 - decay_[j]) * y_j + phi_sq_ * delta_[j];
    if (params_.robust.smoothing != 0.0) next += per_layer_output_change(activation(), smooth_[j]);
    return next;
  }
  bool step_valid() const { return valid_; }
  void apply();

  bool in_deadzone() const { return in_deadzone_; }
  double emod_nu() const { return emod_nu_; }
  double phi_squared() const { return phi_sq_; }
  const std::optional<std::string>& fault() const { return fault_; }

  // iterations.csv: the lap's counts of the modifications that are on (none in the thesis).
  void lap_columns(ColumnSink& out, double control_steps) const;
  void start_lap();

 private:
  CmacNetworkParams params_;
  const char* which_;
  int first_column_;
  int outputs_;
  NetworkGains gains_;
  double tc_;
  bool leakage_active_only_;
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

}  // namespace fdcmac
