#include "fdcmac/control/forward_cmac.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/control/lyapunov.hpp"

namespace fdcmac {
namespace {

const char* const kSignalNames[kCmacSignalCount] = {"q1", "q2", "dq1", "dq2", "q1d", "q2d", "dq1d", "dq2d", "ddq1d", "ddq2d"};

// Smallest eigenvalue of the symmetric [[a, b], [b, c]].
double min_eigenvalue(double a, double b, double c) {
  const double mean = 0.5 * (a + c);
  const double half_diff = 0.5 * (a - c);
  return mean - std::sqrt(half_diff * half_diff + b * b);
}

Cmac make_network(const CmacNetworkParams& net, int outputs, const char* which) {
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

ForwardCmacGains method_preset(int method) {
  ForwardCmacGains g;
  switch (method) {  // Table 4.1
    case 1:
      g.beta = {0.5, 0.5, 0.5, 1.0, 1.0};
      g.nu = {0.5, 0.5, 0.5, 0.5, 0.5};
      g.gamma = {0.0, 0.0, 0.0, 0.0, 0.0};
      break;
    case 2:
      g.beta = {0.05, 0.05, 0.05, 0.05, 0.05};
      g.nu = {0.0, 0.0, 0.0, 0.0, 0.0};
      g.gamma = {1000.0, 1000.0, 1000.0, 1000.0, 1000.0};
      break;
    case 3:
      g.beta = {0.05, 0.05, 0.05, 5.0, 5.0};
      g.nu = {0.0, 0.0, 0.0, 0.01, 0.01};  // [E10]
      g.gamma = {1000.0, 1000.0, 1000.0, 0.0, 0.0};
      break;
    default:
      throw std::invalid_argument(fmt::format("method_preset: method must be 1, 2 or 3, got {}", method));
  }
  return g;
}

ForwardCmac::ForwardCmac(const Arm& model, const ForwardCmacParams& params)
    : model_(model),
      params_(params),
      cm_(make_network(params.cmac_m, 3, "cmac_m")),
      cf_(make_network(params.cmac_f, 2, "cmac_f")) {
  const double tc = params.control_period;
  if (!std::isfinite(tc) || tc <= 0.0) throw std::invalid_argument("ForwardCmac: control_period must be > 0");
  if (!std::isfinite(params.alpha) || params.alpha < 0.0) throw std::invalid_argument("ForwardCmac: alpha must be >= 0");
  if (!std::isfinite(params.pd_floor) || params.pd_floor <= 0.0) throw std::invalid_argument("ForwardCmac: pd_floor must be > 0");
  for (int i = 0; i < 5; ++i) {
    const double b = params.gains.beta[i], n = params.gains.nu[i], g = params.gains.gamma[i];
    if (!(b >= 0.0) || !(n >= 0.0) || !(g >= 0.0) || !std::isfinite(b * n * g + b + n + g)) {
      throw std::invalid_argument(fmt::format("ForwardCmac: beta, nu, gamma[{}] must be finite and >= 0", i + 1));
    }
    if (tc * b * n >= 1.0) {
      throw std::invalid_argument(fmt::format("ForwardCmac: Tc·beta·nu[{}] = {} must be < 1 (the Euler leakage step)", i + 1, tc * b * n));
    }
  }
  for (int n = 0; n < 2; ++n) {
    const RobustUpdateParams& rb = n == 0 ? params.cmac_m.robust : params.cmac_f.robust;
    const char* which = n == 0 ? "cmac_m" : "cmac_f";
    for (double v : {rb.e_modification, rb.deadzone, rb.smoothing}) {
      if (!(v >= 0.0) || !std::isfinite(v)) {
        throw std::invalid_argument(fmt::format("ForwardCmac: {} e_modification, deadzone, smoothing must be finite and >= 0", which));
      }
    }
    // Smoothing alone scales a layer-alternating weight pattern by 1 − 2·Tc·β·ν_s per step:
    // Tc·β·ν_s ≤ ½ keeps every smoothing mode decaying without sign flips.
    for (int i = n == 0 ? 0 : 3; i < (n == 0 ? 3 : 5); ++i) {
      if (tc * params.gains.beta[i] * rb.smoothing > 0.5) {
        throw std::invalid_argument(fmt::format("ForwardCmac: {} Tc·beta[{}]·smoothing = {} must be <= 0.5", which, i + 1,
                                                tc * params.gains.beta[i] * rb.smoothing));
      }
    }
  }
  share_ = params.share_activation && params.cmac_m.inputs == params.cmac_f.inputs &&
           same_addressing(params.cmac_m.cmac, params.cmac_f.cmac);
  const Mat4 A = error_dynamics_matrix(params.G1, params.G2);  // [E1]
  P_ = solve_continuous_lyapunov(A, params.lyapunov_q);
  PBt_ = (P_ * error_input_matrix()).transpose();
  // Ĉ_M = I and Ĉ_F = 0 at the start (ch. 4.1).
  cm_.set_constant_output(0, 1.0);
  cm_.set_constant_output(1, 0.0);
  cm_.set_constant_output(2, 1.0);
  cf_.set_constant_output(0, 0.0);
  cf_.set_constant_output(1, 0.0);
}

void ForwardCmac::gather(const CmacNetworkParams& net, const ControlInput& in, double* x) const {
  // All ten values in CmacSignal order, then a table look-up per input: no branch per input.
  const double all[kCmacSignalCount] = {in.q(0),      in.q(1),      in.dq(0),     in.dq(1),      in.ref.q(0),
                                        in.ref.q(1),  in.ref.dq(0), in.ref.dq(1), in.ref.ddq(0), in.ref.ddq(1)};
  const std::size_t n = net.inputs.size();
  for (std::size_t i = 0; i < n; ++i) x[i] = all[static_cast<int>(net.inputs[i])];
}

Vec2 ForwardCmac::compute(const ControlInput& in) {
  StepTerms& t = terms_;
  const ForwardCmacGains& k = params_.gains;
  t.e1 = in.q - in.ref.q;
  t.e2 = in.dq - in.ref.dq;
  Vec4 z;
  z << t.e1, t.e2;

  double x[kCmacMaxInputs];
  gather(params_.cmac_m, in, x);
  cm_.activate(x, act_m_);
  if (share_) {
    cf_.adopt_addressing_statistics(cm_);  // C_F would have addressed exactly these cells
  } else {
    gather(params_.cmac_f, in, x);
    cf_.activate(x, act_f_);
  }
  const CmacActivation& act_f = share_ ? act_m_ : act_f_;
  double ym[3], yf[2];
  cm_.evaluate(act_m_, ym);
  cf_.evaluate(act_f, yf);

  // Model estimate g [E3]: the nominal model's M⁻¹ and −M⁻¹V (−M⁻¹(V + G) with gravity) at
  // the measured state.
  const Mat2 minv = model_.inverse_mass_matrix(in.q);
  const Vec2 f = -(minv * model_.bias_vector(in.q, in.dq));
  t.g = {minv(0, 0), minv(0, 1), minv(1, 1), f(0), f(1)};

  // eq. 7.2.0.15 with u_ND; [E2]: −Ĉ_F, Ĉ_F modelling −M⁻¹V. With the model prior (beyond the
  // thesis) Ĉ_F = g4,5 + the network's output: the network learns only the model's residual.
  const Vec2 cf_out = params_.cmac_f_model_prior ? Vec2(f(0) + yf[0], f(1) + yf[1]) : Vec2(yf[0], yf[1]);
  const Vec2 ddq_ff = params_.feedforward ? in.ref.ddq : Vec2::Zero();
  t.u_w = -cf_out + ddq_ff - params_.G1 * t.e1 - params_.G2 * t.e2;
  t.zPB = PBt_ * z;                                          // [ε4 ε5] = zᵀPB [E9]
  t.u_nd = -params_.alpha * t.u_w.squaredNorm() * t.zPB;    // −α‖u_w‖² BᵀPᵀz
  const Vec2 v = t.u_w + t.u_nd;
  const double det = ym[0] * ym[2] - ym[1] * ym[1];         // Ĉ_M ≻ 0 is kept by the projection
  t.tau = Vec2(ym[2] * v(0) - ym[1] * v(1), -ym[1] * v(0) + ym[0] * v(1)) / det;

  // eq. 7.2.0.21–22 [E5]: ε1 = τ1ε4, ε2 = τ2ε4 + τ1ε5, ε3 = τ2ε5.
  const double e4 = t.zPB(0), e5 = t.zPB(1);
  t.epsilon = {t.tau(0) * e4, t.tau(1) * e4 + t.tau(0) * e5, t.tau(1) * e5, e4, e5};

  t.y = {ym[0], ym[1], ym[2], cf_out(0), cf_out(1)};

  view_.cmac_minv = Eigen::Vector3d(ym[0], ym[1], ym[2]);
  view_.cmac_f = cf_out;
  view_.model_minv = Eigen::Vector3d(t.g[0], t.g[1], t.g[2]);
  view_.model_f = f;

  // Robust modifications per network n (0: C_M, 1: C_F; robust_update.hpp): the deadzone
  // switches off φε and the e-modification, which adds ν_e‖z‖ to the leakage ν.
  const RobustUpdateParams* robust[2] = {&params_.cmac_m.robust, &params_.cmac_f.robust};
  t.z_norm = z.norm();
  ++control_steps_lap_;
  for (int n = 0; n < 2; ++n) {
    t.in_deadzone[n] = t.z_norm < robust[n]->deadzone;
    t.emod_nu[n] = robust[n]->e_modification != 0.0 && !t.in_deadzone[n] ? robust[n]->e_modification * t.z_norm : 0.0;
    deadzone_steps_lap_[n] += t.in_deadzone[n] ? 1 : 0;
    emod_nu_sum_lap_[n] += t.emod_nu[n];
  }

  // Euler step of eq. 2.5.0.19: ŵ ← (1 − Tcβν) ŵ + φ·Tcβ(ε + γ(g − y)), with ν + ν_e‖z‖ for ν
  // and ε = 0 in the deadzone.
  const double tc = params_.control_period;
  double delta[5], decay[5];
  bool valid[2] = {true, true};  // every decay factor 1 − c > 0
  for (int i = 0; i < 5; ++i) {
    const int n = i < 3 ? 0 : 1;
    const double eps = t.in_deadzone[n] ? 0.0 : t.epsilon[i];
    delta[i] = tc * k.beta[i] * (eps + k.gamma[i] * (t.g[i] - t.y[i]));
    if (t.emod_nu[n] == 0.0) {
      decay[i] = tc * k.beta[i] * k.nu[i];  // < 1 (constructor)
    } else {
      decay[i] = tc * k.beta[i] * (k.nu[i] + t.emod_nu[n]);
      valid[n] = valid[n] && decay[i] < 1.0;  // NaN fails too
    }
  }
  for (int n = 0; n < 2; ++n) {
    // Fail, not clamp: a clamped factor 0 would silently erase the whole table, and a factor
    // ≤ 0 means ‖z‖ ≥ 1/(Tc·β·ν_e), far outside any run that is still tracking.
    if (!valid[n] && !robust_fault_) {
      robust_fault_ = fmt::format("{} e-modification: decay factor 1 - Tc·beta·(nu + e_modification·|z|) <= 0 at |z| = {:.6g}; "
                                  "that network's weights were left unchanged", n == 0 ? "cmac_m" : "cmac_f", t.z_norm);
    }
  }
  t.phi_m_sq = cm_.phi_squared_norm(act_m_);
  t.phi_f_sq = share_ ? t.phi_m_sq : cf_.phi_squared_norm(act_f);  // a function of the activation alone

  // Weight smoothing: every increment from the weights before this step.
  double smooth[5][kCmacMaxLayers];
  for (int n = 0; n < 2; ++n) {
    if (robust[n]->smoothing == 0.0) continue;
    const Cmac& net = n == 0 ? cm_ : cf_;
    const CmacActivation& act = n == 0 ? act_m_ : act_f;
    double dev[kCmacMaxLayers];
    for (int i = n == 0 ? 0 : 3; i < (n == 0 ? 3 : 5); ++i) {
      smoothing_increments(net, act, i - (n == 0 ? 0 : 3), tc * k.beta[i] * robust[n]->smoothing, smooth[i], dev);
      for (int l = 0; l < act.count; ++l) smoothing_sq_sum_lap_[n] += dev[l] * dev[l];
      smoothing_terms_lap_[n] += static_cast<std::uint64_t>(act.count);
    }
  }

  // Projection [E8]: predict Ĉ_M at this input after the step; keep it ≻ pd_floor·I.
  double next[3];
  for (int i = 0; i < 3; ++i) {
    next[i] = (1.0 - decay[i]) * ym[i] + t.phi_m_sq * delta[i];
    if (robust[0]->smoothing != 0.0) next[i] += per_layer_output_change(act_m_, smooth[i]);
  }
  t.rejected = valid[0] && !(min_eigenvalue(next[0], next[1], next[2]) >= params_.pd_floor);
  auto step = [this](Cmac& net, const CmacActivation& act, const double* c, const double* d, int outputs,
                     const double (*inc)[kCmacMaxLayers]) {
    for (int j = 0; j < outputs; ++j) {
      if (c[j] == 0.0) continue;
      if (params_.leakage_active_only) net.decay_active(act, j, c[j]);
      else net.decay_column(j, c[j]);
    }
    net.update(act, d);
    if (inc != nullptr) {
      for (int j = 0; j < outputs; ++j) net.add_per_layer(act, j, inc[j]);
    }
  };
  if (t.rejected) {
    ++rejections_lap_;
    ++rejections_total_;
  } else if (valid[0]) {
    step(cm_, act_m_, decay, delta, 3, robust[0]->smoothing != 0.0 ? smooth : nullptr);
  }
  if (valid[1]) step(cf_, act_f, decay + 3, delta + 3, 2, robust[1]->smoothing != 0.0 ? smooth + 3 : nullptr);

  non_finite_ = !t.tau.allFinite() || !std::isfinite(ym[0] + ym[1] + ym[2] + yf[0] + yf[1]);
  return t.tau;
}

void ForwardCmac::trace_columns(ColumnSink& out) const {
  // Fig 5.3: ‖η‖ (state-error term) and ‖γφ(g − φᵀŵ)‖ (learning term) of each weight group,
  // in weight-rate units before β.
  const StepTerms& t = terms_;
  const ForwardCmacGains& k = params_.gains;
  double eta_m = 0.0, learn_m = 0.0, eta_f = 0.0, learn_f = 0.0;
  for (int i = 0; i < 3; ++i) {
    eta_m += t.epsilon[i] * t.epsilon[i];
    learn_m += std::pow(k.gamma[i] * (t.g[i] - t.y[i]), 2);
  }
  for (int i = 3; i < 5; ++i) {
    eta_f += t.epsilon[i] * t.epsilon[i];
    learn_f += std::pow(k.gamma[i] * (t.g[i] - t.y[i]), 2);
  }
  const double pm = std::sqrt(t.phi_m_sq), pf = std::sqrt(t.phi_f_sq);
  const char* unit = "weight-rate units, before β";
  out.put("eta_norm_cm", unit, "‖η‖ = ‖φ‖·‖ε‖ of C_M's state-error term (i = 1..3)", pm * std::sqrt(eta_m));
  out.put("learning_norm_cm", unit, "‖γφ(g − φᵀŵ)‖ of C_M's learning term", pm * std::sqrt(learn_m));
  out.put("eta_norm_cf", unit, "‖η‖ of C_F's state-error term (i = 4, 5)", pf * std::sqrt(eta_f));
  out.put("learning_norm_cf", unit, "‖γφ(g − φᵀŵ)‖ of C_F's learning term", pf * std::sqrt(learn_f));
  out.put("projection_rejected", "—", "1 if this step's C_M update was rejected", t.rejected ? 1.0 : 0.0);
}

void ForwardCmac::lap_columns(ColumnSink& out) const {
  const CmacStatistics sm = cm_.statistics(), sf = cf_.statistics();
  const std::uint64_t clamped = sm.clamped_inputs + sf.clamped_inputs;
  out.put("projection_rejections", "count", "C_M updates rejected by the projection in this lap",
          static_cast<double>(rejections_lap_));
  out.put("clamped_inputs", "count", "network input components clamped to their domain in this lap (both networks)",
          static_cast<double>(clamped - clamped_lap_start_));
  out.put("cells_touched", "count", "distinct table rows addressed so far (both networks, cumulative)",
          static_cast<double>(sm.touched_rows + sf.touched_rows));
  out.put("collisions", "count",
          "distinct lattice cells that hashed onto a row owned by another cell, so far (both networks)",
          static_cast<double>(sm.collisions + sf.collisions));
  // Only for the modifications that are on, so thesis outputs keep their columns.
  const double steps = static_cast<double>(control_steps_lap_);
  for (int n = 0; n < 2; ++n) {
    const RobustUpdateParams& rb = n == 0 ? params_.cmac_m.robust : params_.cmac_f.robust;
    const bool m = n == 0;
    if (rb.deadzone != 0.0) {
      out.put(m ? "cmac_m_deadzone_steps" : "cmac_f_deadzone_steps", "count",
              "control steps of the lap with ‖z‖ < `deadzone` (state-error learning off)",
              static_cast<double>(deadzone_steps_lap_[n]));
    }
    if (rb.e_modification != 0.0) {
      out.put(m ? "cmac_m_emod_nu_mean" : "cmac_f_emod_nu_mean", "— (as ν)",
              "lap mean over control steps of the e-modification's extra leakage ν_e‖z‖ (0 in the deadzone)",
              steps > 0 ? emod_nu_sum_lap_[n] / steps : 0.0);
    }
    if (rb.smoothing != 0.0) {  // RMS of ŵ_l − w̄_l over the lap's steps, layers and columns
      const double terms = static_cast<double>(smoothing_terms_lap_[n]);
      out.put(m ? "cmac_m_smoothing_rms_dev_per_kg_m2" : "cmac_f_smoothing_rms_dev_rad_s2", m ? "1/(kg·m²)" : "rad/s²",
              "RMS over the lap's control steps, active layers and columns of ŵ_l − w̄_l, the distance of an active "
              "weight from the mean of its two adjacent layers' (before the step)",
              terms > 0 ? std::sqrt(smoothing_sq_sum_lap_[n] / terms) : 0.0);
    }
  }
}

void ForwardCmac::start_lap() {
  const CmacStatistics sm = cm_.statistics(), sf = cf_.statistics();
  rejections_lap_ = 0;
  clamped_lap_start_ = sm.clamped_inputs + sf.clamped_inputs;
  control_steps_lap_ = 0;
  deadzone_steps_lap_ = {};
  emod_nu_sum_lap_ = {};
  smoothing_sq_sum_lap_ = {};
  smoothing_terms_lap_ = {};
}

std::optional<std::string> ForwardCmac::fault() const {
  if (non_finite_) return std::string("non-finite CMAC output or torque");
  if (robust_fault_) return robust_fault_;
  return std::nullopt;
}

}  // namespace fdcmac
