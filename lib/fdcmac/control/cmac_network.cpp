#include "fdcmac/control/cmac_network.hpp"

#include <cmath>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace fdcmac {
namespace {

Cmac make_cmac(std::size_t signals, const CmacParams& cmac, int outputs, const char* which) {
  if (signals == 0) throw std::invalid_argument(fmt::format("ForwardCmac: {} has no inputs", which));
  if (signals != cmac.inputs.size()) {
    throw std::invalid_argument(fmt::format("ForwardCmac: {} has {} signals but {} input domains", which,
                                            signals, cmac.inputs.size()));
  }
  CmacParams p = cmac;
  p.outputs = outputs;
  return Cmac(p);
}

bool is_identity(const std::vector<int>& index) {
  for (std::size_t i = 0; i < index.size(); ++i)
    if (index[i] != static_cast<int>(i)) return false;
  return true;
}

}  // namespace

CmacNetworkParams default_network_params(int joints) {
  CmacNetworkParams net;
  for (const std::string& name : default_joint_signal_names(joints)) {
    const CmacSignal s = *parse_joint_signal(name);
    const auto d = default_joint_signal_domain(s, joints);
    net.inputs.push_back(s);
    net.cmac.inputs.push_back(CmacInputDomain{d.first, d.second, 8});  // kDefaultCells (forward_cmac_config.hpp)
  }
  net.cmac.layers = 16;
  net.cmac.table_size = std::size_t{1} << 16;
  return net;
}

CmacNetwork::CmacNetwork(const CmacNetworkParams& params, int joints, int outputs, const char* which, int first_column,
                         const NetworkGains& gains, double control_period, bool leakage_active_only)
    : CmacNetwork(joint_signal_indices(params.inputs, joints, which), params.cmac, params.robust, outputs, which, first_column, gains, control_period,
                  leakage_active_only) {}

CmacNetwork::CmacNetwork(std::vector<int> signal_index, const CmacParams& cmac, const RobustUpdateParams& robust, int outputs,
                         const char* which, int first_column, const NetworkGains& gains, double control_period,
                         bool leakage_active_only)
    : signal_index_(std::move(signal_index)),
      identity_signals_(is_identity(signal_index_)),
      robust_(robust),
      which_(which),
      first_column_(first_column),
      outputs_(outputs),
      gains_(gains),
      tc_(control_period),
      leakage_active_only_(leakage_active_only),
      leaks_(robust.e_modification != 0.0),
      factors_in_range_(true),
      net_(make_cmac(signal_index_.size(), cmac, outputs, which)) {
  // step_coefficients' factor without the e-modification, the same expression.
  for (int j = 0; j < outputs_; ++j) {
    const double c = tc_ * gains_.beta[static_cast<std::size_t>(j)] * gains_.nu[static_cast<std::size_t>(j)];
    leaks_ = leaks_ || c != 0.0;
    factors_in_range_ = factors_in_range_ && c >= 0.0 && c < 1.0;
  }
}

void CmacNetwork::check_robust() const {
  const RobustUpdateParams& rb = robust_;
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

void CmacNetwork::share_activation(const CmacNetwork& twin) { twin_ = &twin; }

bool CmacNetwork::step_coefficients_wide(bool in_deadzone, double emod_nu, const double* epsilon, const double* g,
                                         const double* y) {
  return step_coefficients<kMaxOutputs>(in_deadzone, emod_nu, epsilon, g, y);
}

void CmacNetwork::set_decay_fault(double z_norm) {
  fault_ = fmt::format("{} e-modification: decay factor 1 - Tc·beta·(nu + e_modification·|z|) <= 0 at |z| = {:.6g}; "
                       "that network's weights were left unchanged", which_, z_norm);
}

void CmacNetwork::lap_columns(ColumnSink& out, double control_steps) const {
  // Only for the modifications that are on, so thesis outputs keep their columns.
  const RobustUpdateParams& rb = robust_;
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
