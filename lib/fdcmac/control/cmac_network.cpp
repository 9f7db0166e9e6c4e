#include "fdcmac/control/cmac_network.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace fdcmac {
namespace {

const char* const kSignalNames[kCmacSignalCount] = {"q1", "q2", "dq1", "dq2", "q1d", "q2d", "dq1d", "dq2d", "ddq1d", "ddq2d"};

Cmac make_cmac(const CmacNetworkParams& net, int outputs, const char* which) {
  if (net.inputs.empty()) throw std::invalid_argument(fmt::format("ForwardCmac: {} has no inputs", which));
  if (net.inputs.size() != net.cmac.inputs.size()) {
    throw std::invalid_argument(fmt::format("ForwardCmac: {} has {} signals but {} input domains", which,
                                            net.inputs.size(), net.cmac.inputs.size()));
  }
  CmacParams p = net.cmac;
  p.outputs = outputs;
  return Cmac(p);
}

}  // namespace

const char* signal_name(CmacSignal s) { return kSignalNames[static_cast<int>(s)]; }

bool signal_from_name(const std::string& name, CmacSignal& out) {
  for (int i = 0; i < kCmacSignalCount; ++i) {
    if (name == kSignalNames[i]) {
      out = static_cast<CmacSignal>(i);
      return true;
    }
  }
  return false;
}

const std::vector<std::string>& all_signal_names() {
  static const std::vector<std::string> names(std::begin(kSignalNames), std::end(kSignalNames));
  return names;
}

std::pair<double, double> default_signal_domain(CmacSignal s) {
  switch (s) {
    case CmacSignal::q1:
    case CmacSignal::q1d: return {0.0, M_PI};
    case CmacSignal::q2:
    case CmacSignal::q2d: return {-M_PI, 0.0};
    default: return {-1.0, 1.0};  // rad/s and rad/s² (ch. 7.1)
  }
}

double signal_value(CmacSignal s, const ControlInput& in) {
  switch (s) {
    case CmacSignal::q1: return in.q(0);
    case CmacSignal::q2: return in.q(1);
    case CmacSignal::dq1: return in.dq(0);
    case CmacSignal::dq2: return in.dq(1);
    case CmacSignal::q1d: return in.ref.q(0);
    case CmacSignal::q2d: return in.ref.q(1);
    case CmacSignal::dq1d: return in.ref.dq(0);
    case CmacSignal::dq2d: return in.ref.dq(1);
    case CmacSignal::ddq1d: return in.ref.ddq(0);
    case CmacSignal::ddq2d: return in.ref.ddq(1);
  }
  return 0.0;
}

CmacNetwork::CmacNetwork(const CmacNetworkParams& params, int outputs, const char* which, int first_column,
                         const NetworkGains& gains, double control_period, bool leakage_active_only)
    : params_(params),
      which_(which),
      first_column_(first_column),
      outputs_(outputs),
      gains_(gains),
      tc_(control_period),
      leakage_active_only_(leakage_active_only),
      net_(make_cmac(params, outputs, which)) {}

void CmacNetwork::check_robust() const {
  const RobustUpdateParams& rb = params_.robust;
  for (double v : {rb.e_modification, rb.deadzone, rb.smoothing}) {
    if (!(v >= 0.0) || !std::isfinite(v)) {
      throw std::invalid_argument(fmt::format("ForwardCmac: {} e_modification, deadzone, smoothing must be finite and >= 0", which_));
    }
  }
  // Smoothing alone scales a layer-alternating weight pattern by 1 − 2·Tc·β·ν_s per step:
  // Tc·β·ν_s ≤ ½ keeps every smoothing mode decaying without sign flips.
  for (int j = 0; j < outputs_; ++j) {
    if (tc_ * gains_.beta[j] * rb.smoothing > 0.5) {
      throw std::invalid_argument(fmt::format("ForwardCmac: {} Tc·beta[{}]·smoothing = {} must be <= 0.5", which_,
                                              first_column_ + j + 1, tc_ * gains_.beta[j] * rb.smoothing));
    }
  }
}

void CmacNetwork::activate(const ControlInput& in) {
  if (twin_ != nullptr) {
    net_.adopt_addressing_statistics(twin_->net_);  // it addressed exactly these cells
    return;
  }
  // All ten values in CmacSignal order, then a table look-up per input: no branch per input.
  const double all[kCmacSignalCount] = {in.q(0),      in.q(1),      in.dq(0),     in.dq(1),      in.ref.q(0),
                                        in.ref.q(1),  in.ref.dq(0), in.ref.dq(1), in.ref.ddq(0), in.ref.ddq(1)};
  double x[kCmacMaxInputs];
  const std::size_t n = params_.inputs.size();
  for (std::size_t i = 0; i < n; ++i) x[i] = all[static_cast<int>(params_.inputs[i])];
  net_.activate(x, own_);
}

void CmacNetwork::share_activation(const CmacNetwork& twin) { twin_ = &twin; }

void CmacNetwork::prepare_step(double z_norm, const double* epsilon, const double* g, const double* y) {
  // Locals throughout, stored at the end: the members would alias epsilon, g and y for the
  // compiler, which would then reload every coefficient in the loop.
  const RobustUpdateParams& rb = params_.robust;
  const double tc = tc_;
  const bool in_deadzone = z_norm < rb.deadzone;
  const double emod_nu = rb.e_modification != 0.0 && !in_deadzone ? rb.e_modification * z_norm : 0.0;
  deadzone_steps_lap_ += in_deadzone ? 1 : 0;
  emod_nu_sum_lap_ += emod_nu;

  double delta[kMaxOutputs] = {}, decay[kMaxOutputs] = {};
  bool valid = true;  // every decay factor 1 − c > 0
  const int m = outputs_;
  for (int j = 0; j < kMaxOutputs && j < m; ++j) {
    const double beta = gains_.beta[j];
    const double eps = in_deadzone ? 0.0 : epsilon[j];
    delta[j] = tc * beta * (eps + gains_.gamma[j] * (g[j] - y[j]));
    if (emod_nu == 0.0) {
      decay[j] = tc * beta * gains_.nu[j];  // < 1 (ForwardCmac's constructor)
    } else {
      decay[j] = tc * beta * (gains_.nu[j] + emod_nu);
      valid = valid && decay[j] < 1.0;  // NaN fails too
    }
  }
  for (int j = 0; j < kMaxOutputs; ++j) {
    delta_[j] = delta[j];
    decay_[j] = decay[j];
  }
  in_deadzone_ = in_deadzone;
  emod_nu_ = emod_nu;
  valid_ = valid;
  // Fail, not clamp: a clamped factor 0 would silently erase the whole table, and a factor
  // ≤ 0 means ‖z‖ ≥ 1/(Tc·β·ν_e), far outside any run that is still tracking.
  if (!valid_ && !fault_) {
    fault_ = fmt::format("{} e-modification: decay factor 1 - Tc·beta·(nu + e_modification·|z|) <= 0 at |z| = {:.6g}; "
                         "that network's weights were left unchanged", which_, z_norm);
  }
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

void CmacNetwork::apply() {
  if (!valid_) return;
  const CmacActivation& act = activation();
  for (int j = 0; j < outputs_; ++j) {
    if (decay_[j] == 0.0) continue;
    if (leakage_active_only_) net_.decay_active(act, j, decay_[j]);
    else net_.decay_column(j, decay_[j]);
  }
  net_.update(act, delta_);
  if (params_.robust.smoothing != 0.0) {
    for (int j = 0; j < outputs_; ++j) net_.add_per_layer(act, j, smooth_[j]);
  }
}

void CmacNetwork::lap_columns(ColumnSink& out, double control_steps) const {
  // Only for the modifications that are on, so thesis outputs keep their columns.
  const RobustUpdateParams& rb = params_.robust;
  const bool m = first_column_ == 0;
  if (rb.deadzone != 0.0) {
    out.put(m ? "cmac_m_deadzone_steps" : "cmac_f_deadzone_steps", "count",
            "control steps of the lap with ‖z‖ < `deadzone` (state-error learning off)",
            static_cast<double>(deadzone_steps_lap_));
  }
  if (rb.e_modification != 0.0) {
    out.put(m ? "cmac_m_emod_nu_mean" : "cmac_f_emod_nu_mean", "— (as ν)",
            "lap mean over control steps of the e-modification's extra leakage ν_e‖z‖ (0 in the deadzone)",
            control_steps > 0 ? emod_nu_sum_lap_ / control_steps : 0.0);
  }
  if (rb.smoothing != 0.0) {  // RMS of ŵ_l − w̄_l over the lap's steps, layers and columns
    const double terms = static_cast<double>(smoothing_terms_lap_);
    out.put(m ? "cmac_m_smoothing_rms_dev_per_kg_m2" : "cmac_f_smoothing_rms_dev_rad_s2", m ? "1/(kg·m²)" : "rad/s²",
            "RMS over the lap's control steps, active layers and columns of ŵ_l − w̄_l, the distance of an active "
            "weight from the mean of its two adjacent layers' (before the step)",
            terms > 0 ? std::sqrt(smoothing_sq_sum_lap_ / terms) : 0.0);
  }
}

void CmacNetwork::start_lap() {
  deadzone_steps_lap_ = 0;
  emod_nu_sum_lap_ = 0.0;
  smoothing_sq_sum_lap_ = 0.0;
  smoothing_terms_lap_ = 0;
}

}  // namespace fdcmac
