// ForwardCmacT's definitions (control/forward_cmac.hpp), included only by its two instantiation
// units. The expressions are the two-link controller's, in its order (the design's rule: the
// two-link form is the generic one); where the arithmetic differs by model it is an overload of
// control/small_linalg.hpp or of forward_cmac_detail below, chosen by type.
#pragma once

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/control/forward_cmac.hpp"
#include "fdcmac/control/lyapunov.hpp"
#include "fdcmac/control/small_linalg.hpp"

namespace fdcmac {
namespace forward_cmac_detail {

// The nominal model behind its handle.
inline const Arm& model_of(const Arm& model) { return model; }
inline const ArmDynamics& model_of(const std::shared_ptr<const ArmDynamics>& model) {
  if (model == nullptr) throw std::invalid_argument("ForwardCmac: no model");
  return *model;
}
inline int joints_of(const Arm& /*model*/) { return ArmTraits<Arm>::kJoints; }
inline int joints_of(const ArmDynamics& model) { return model.joints(); }

// A = [[0, I], [−G1, −G2]] and B = [0; I] of the error system [E1]: the two-link 4×4 and 4×2,
// or 2n×2n and 2n×n.
inline Eigen::Matrix<double, 4, 2> error_input(const Mat2& /*G1*/) { return error_input_matrix(); }
inline MatX error_input(const MatX& G1) { return error_input_matrix(static_cast<int>(G1.rows())); }

// Per-column storage: fixed five on two joints, sized on a chain.
inline void size_columns(std::array<double, 5>& /*c*/, int /*count*/) {}
inline void size_columns(std::array<double, 3>& /*c*/, int /*count*/) {}
inline void size_columns(std::vector<double>& c, int count) { c.assign(static_cast<std::size_t>(count), 0.0); }

inline void check_joints(int joints) {
  if (joints < 1 || joints > kForwardCmacMaxJoints) {
    throw std::invalid_argument(fmt::format("ForwardCmac: joints must be 1 … {}, got {}", kForwardCmacMaxJoints, joints));
  }
}

template <class M>
void check_size(const M& m, Eigen::Index rows, int joints, const char* what) {
  if (m.rows() != rows || m.cols() != rows) {
    throw std::invalid_argument(fmt::format("ForwardCmac: {} must be {}x{} for a {}-joint arm, got {}x{}", what, rows, rows, joints,
                                            m.rows(), m.cols()));
  }
}

// The parameters with the defaults of a chain's empty members filled, after checking the joint
// count against the model's.
template <class Model>
ForwardCmacParamsT<Model> resolved(ForwardCmacParamsT<Model> p, int model_joints, const std::string& model_name) {
  check_joints(p.joints);
  const int n = p.joints;
  if (model_joints != n) {
    throw std::invalid_argument(fmt::format("ForwardCmac: the model ({}) has {} joints, the controller {}", model_name,
                                            model_joints, n));
  }
  if (p.G1.size() == 0) p.G1 = 0.5 * ForwardCmacParamsT<Model>::Mat::Identity(n, n);
  if (p.G2.size() == 0) p.G2 = 0.5 * ForwardCmacParamsT<Model>::Mat::Identity(n, n);
  if (p.lyapunov_q.size() == 0) p.lyapunov_q = ForwardCmacParamsT<Model>::StateMat::Identity(2 * n, 2 * n);
  if (p.gains.beta.empty() && p.gains.nu.empty() && p.gains.gamma.empty()) p.gains = method_preset(3, n);
  check_size(p.G1, n, n, "G1");
  check_size(p.G2, n, n, "G2");
  check_size(p.lyapunov_q, 2 * n, n, "lyapunov_q");
  const auto columns = static_cast<std::size_t>(cmac_m_outputs(n) + n);
  if (p.gains.beta.size() != columns || p.gains.nu.size() != columns || p.gains.gamma.size() != columns) {
    throw std::invalid_argument(fmt::format("ForwardCmac: beta, nu, gamma need {} columns each (n(n+1)/2 + n for n = {})",
                                            columns, n));
  }
  return p;
}
inline std::string model_name(const Arm& /*model*/) { return "two-link arm"; }
inline std::string model_name(const ArmDynamics& model) { return model.source(); }

// β, ν, γ of columns first … first + count − 1; C_F's printed sign of eq. 5.2.0.4–5 [E3] is a
// negative γ.
inline NetworkGains network_gains(const ForwardCmacGains& k, int first, int count, bool negate_gamma) {
  NetworkGains g;
  for (int j = 0; j < count; ++j) {
    const auto c = static_cast<std::size_t>(first + j);
    const auto o = static_cast<std::size_t>(j);
    g.beta[o] = k.beta[c];
    g.nu[o] = k.nu[c];
    g.gamma[o] = negate_gamma ? -k.gamma[c] : k.gamma[c];
  }
  return g;
}

}  // namespace forward_cmac_detail

template <class Model>
const Model& ForwardCmacT<Model>::model() const {
  return forward_cmac_detail::model_of(model_);
}

template <class Model>
ForwardCmacT<Model>::ForwardCmacT(ModelHandle model, const Params& params)
    : model_(std::move(model)),
      params_(forward_cmac_detail::resolved(params, forward_cmac_detail::joints_of(forward_cmac_detail::model_of(model_)),
                                            forward_cmac_detail::model_name(forward_cmac_detail::model_of(model_)))),
      n_(params_.joints),
      nm_(cmac_m_outputs(n_)),
      cm_(params_.cmac_m, n_, nm_, "cmac_m", 0, forward_cmac_detail::network_gains(params_.gains, 0, nm_, false),
          params_.control_period, params_.leakage_active_only),
      cf_(params_.cmac_f, n_, n_, "cmac_f", nm_,
          forward_cmac_detail::network_gains(params_.gains, nm_, n_, params_.cmac_f_supervision == CmacFSupervision::printed_sign),
          params_.control_period, params_.leakage_active_only),
      view_(n_) {
  using namespace forward_cmac_detail;
  const Params& p = params_;
  const double tc = p.control_period;
  if (!std::isfinite(tc) || tc <= 0.0) throw std::invalid_argument("ForwardCmac: control_period must be > 0");
  if (p.trained_fraction) trained_m_.emplace(cm_.cmac().rows());
  if (!std::isfinite(p.alpha) || p.alpha < 0.0) throw std::invalid_argument("ForwardCmac: alpha must be >= 0");
  if (!std::isfinite(p.pd_floor) || p.pd_floor <= 0.0) throw std::invalid_argument("ForwardCmac: pd_floor must be > 0");
  for (std::size_t i = 0; i < p.gains.beta.size(); ++i) {
    const double b = p.gains.beta[i], v = p.gains.nu[i], g = p.gains.gamma[i];
    if (!(b >= 0.0) || !(v >= 0.0) || !(g >= 0.0) || !std::isfinite(b * v * g + b + v + g)) {
      throw std::invalid_argument(fmt::format("ForwardCmac: beta, nu, gamma[{}] must be finite and >= 0", i + 1));
    }
    if (tc * b * v >= 1.0) {
      throw std::invalid_argument(fmt::format("ForwardCmac: Tc·beta·nu[{}] = {} must be < 1 (the Euler leakage step)", i + 1, tc * b * v));
    }
  }
  cm_.check_robust();
  cf_.check_robust();
  share_ = p.share_activation && p.cmac_m.inputs == p.cmac_f.inputs && same_addressing(p.cmac_m.cmac, p.cmac_f.cmac);
  G1_ = p.G1;
  G2_ = p.G2;
  P_ = solve_continuous_lyapunov(error_dynamics_matrix(p.G1, p.G2), p.lyapunov_q);  // [E1]
  PBt_ = (P_ * error_input(p.G1)).transpose();
  if (share_) cf_.share_activation(cm_);
  view_.model = &this->model();
  // Ĉ_M = I and Ĉ_F = 0 at the start (ch. 4.1); with C_M's model prior C_M starts at 0
  // (Ĉ_M = M̂⁻¹).
  const double diagonal = p.cmac_m_model_prior ? 0.0 : 1.0;
  for (int i = 0; i < n_; ++i) {
    for (int j = i; j < n_; ++j) cm_.cmac().set_constant_output(upper_triangle_index(i, j, n_), i == j ? diagonal : 0.0);
  }
  for (int i = 0; i < n_; ++i) cf_.cmac().set_constant_output(i, 0.0);
  StepTerms& t = terms_;
  const int columns = nm_ + n_;
  size_columns(t.epsilon, columns);
  size_columns(t.g, columns);
  size_columns(t.target, columns);
  size_columns(t.y, columns);
  size_columns(t.cm_network, nm_);
}

template <class Model>
ArmVec<Model> ForwardCmacT<Model>::compute(const ControlInputT<Model>& in) {
  if constexpr (kJoints == Eigen::Dynamic) {
    if (in.q.size() != n_ || in.dq.size() != n_ || in.ref.q.size() != n_ || in.ref.dq.size() != n_ || in.ref.ddq.size() != n_) {
      throw std::invalid_argument(fmt::format("ForwardCmac: a {}-joint controller got a state or reference of another size", n_));
    }
  }
  double signals[kCmacSignalKinds * (kJoints == Eigen::Dynamic ? kForwardCmacMaxJoints : kJoints)];
  joint_signal_values(in, signals);
  cm_.activate_signals(signals);
  cf_.activate_signals(signals);  // C_M's activation when shared
  double ym[kJoints == Eigen::Dynamic ? kCmacMaxOutputs : upper_triangle_size(kJoints)];
  double yf[kJoints == Eigen::Dynamic ? kCmacMaxOutputs : kJoints];
  CmacNetwork::evaluate_pair(cm_, ym, cf_, yf);  // one pass over the rows when shared
  const Vec tau = control_law(in, ym, yf);

  // The weight step of both networks (eq. 2.5.0.19), then the projection of C_M's; none once
  // learning is frozen (controller.learning_until).
  StepTerms& t = terms_;
  const int nm = this->nm();
  const bool learning = params_.learning_until == 0 || lap_ <= params_.learning_until;
  if (learning) {
    cm_.prepare_step(t.z_norm, t.epsilon.data(), t.target.data(), t.y.data());
    cf_.prepare_step(t.z_norm, t.epsilon.data() + nm, t.target.data() + nm, t.y.data() + nm);
    t.in_deadzone = {cm_.in_deadzone(), cf_.in_deadzone()};
    t.emod_nu = {cm_.emod_nu(), cf_.emod_nu()};
    t.phi_m_sq = cm_.phi_squared();
    t.phi_f_sq = cf_.phi_squared();
    // Fig 5.3's C_M norms (C_M's columns, whose learning target is g).
    eta_norm_cm_sum_lap_ += eta_term_norm(t.phi_m_sq, t.epsilon.data(), 0, nm);
    learning_norm_cm_sum_lap_ += learning_term_norm(t.phi_m_sq, params_.gains.gamma.data(), t.g.data(), t.y.data(), 0, nm);
    t.rejected = cm_.step_valid() && projection_rejects();
    if (t.rejected) {
      cf_.apply();
    } else {
      CmacNetwork::apply_pair(cm_, cf_);  // each nothing when its decay factor was invalid
    }
  } else {
    t.rejected = false;
    t.phi_m_sq = t.phi_f_sq = 0.0;  // no weight step acts: the trace's term norms are zero
  }
  counts_.count_step(t.rejected);
  if (trained_m_) trained_m_->visit(cm_.activation(), learning && cm_.step_valid() && !t.rejected);

  double outputs = 0.0;
  for (int j = 0; j < nm; ++j) outputs += ym[j];
  for (int j = 0; j < n(); ++j) outputs += yf[j];
  if (!tau.allFinite() || !std::isfinite(outputs)) {
    this->set_fault("non-finite CMAC output or torque");
  } else if (cm_.fault()) {
    this->set_fault(*cm_.fault());
  } else if (cf_.fault()) {
    this->set_fault(*cf_.fault());
  }
  return tau;
}

template <class Model>
typename ForwardCmacT<Model>::Vec ForwardCmacT<Model>::control_law(const ControlInputT<Model>& in, const double* ym,
                                                                   const double* yf) {
  StepTerms& t = terms_;
  const int n = this->n(), nm = this->nm();
  t.e1 = in.q - in.ref.q;
  t.e2 = in.dq - in.ref.dq;
  typename Types::ErrorVec z(2 * n);
  z << t.e1, t.e2;

  // Model estimate g [E3]: the nominal model's M⁻¹ and −M⁻¹V (−M⁻¹(V + G) with gravity) at
  // the measured state.
  const auto minv = model_inverse_mass_matrix(model(), in.q);
  const Vec f = -times(minv, model_bias(model(), in.q, in.dq));
  // C_F's supervision target: g_F, or the printed +M̂⁻¹V [E3].
  const bool printed_target = params_.cmac_f_supervision == CmacFSupervision::printed_target;
  for (int i = 0; i < n; ++i) {
    for (int j = i; j < n; ++j) {
      const auto c = static_cast<std::size_t>(upper_triangle_index(i, j, n));
      t.g[c] = t.target[c] = minv(i, j);
    }
  }
  for (int i = 0; i < n; ++i) {
    const auto c = static_cast<std::size_t>(nm + i);
    t.g[c] = f(i);
    t.target[c] = printed_target ? -f(i) : f(i);
  }

  // eq. 7.2.0.15 with u_ND; [E2]: −Ĉ_F, Ĉ_F modelling −M⁻¹V. With the model prior (beyond the
  // thesis) Ĉ_F = g_F + the network's output: the network learns only the model's residual.
  Vec cf_out(n);
  for (int i = 0; i < n; ++i) cf_out(i) = params_.cmac_f_model_prior ? f(i) + yf[i] : yf[i];
  // Likewise Ĉ_M = M̂⁻¹ + the network's output with C_M's model prior.
  double cmo[kJoints == Eigen::Dynamic ? kCmacMaxOutputs : upper_triangle_size(kJoints)];
  for (int c = 0; c < nm; ++c) {
    t.cm_network[static_cast<std::size_t>(c)] = ym[c];
    cmo[c] = params_.cmac_m_model_prior ? t.g[static_cast<std::size_t>(c)] + ym[c] : ym[c];
  }
  const Vec ddq_ff = params_.feedforward ? Vec(in.ref.ddq) : Vec(Vec::Zero(n));
  t.u_w = -cf_out + ddq_ff - times(G1_, t.e1) - times(G2_, t.e2);
  t.zPB = times(PBt_, z);                                    // ε_F = BᵀPz [E9]
  t.u_nd = -params_.alpha * t.u_w.squaredNorm() * t.zPB;    // −α‖u_w‖² BᵀPᵀz
  const Vec v = t.u_w + t.u_nd;
  t.tau = spd_solve(cmo, v);  // Ĉ_M ≻ 0 is kept by the projection (unless `none`)

  // ∂(ε_Fᵀ Ĉ_M τ)/∂Ĉ_M(i, j) over the upper triangle [E5]: τ_j ε_i + τ_i ε_j off the diagonal;
  // two joints: ε1 = τ1ε4, ε2 = τ2ε4 + τ1ε5, ε3 = τ2ε5.
  for (int i = 0; i < n; ++i) {
    for (int j = i; j < n; ++j) {
      const double e = i == j ? t.tau(i) * t.zPB(i) : t.tau(j) * t.zPB(i) + t.tau(i) * t.zPB(j);
      t.epsilon[static_cast<std::size_t>(upper_triangle_index(i, j, n))] = e;
    }
  }
  for (int i = 0; i < n; ++i) t.epsilon[static_cast<std::size_t>(nm + i)] = t.zPB(i);
  for (int c = 0; c < nm; ++c) t.y[static_cast<std::size_t>(c)] = cmo[c];
  for (int i = 0; i < n; ++i) t.y[static_cast<std::size_t>(nm + i)] = cf_out(i);
  t.z_norm = z.norm();

  for (int c = 0; c < nm; ++c) {
    view_.cmac_minv(c) = cmo[c];
    view_.model_minv(c) = t.g[static_cast<std::size_t>(c)];
  }
  view_.cmac_f = cf_out;
  view_.model_f = f;
  view_.q = in.q;
  view_.dq = in.dq;
  return t.tau;
}

template <class Model>
bool ForwardCmacT<Model>::projection_rejects() const {
  if (params_.projection == CmacMProjection::none) return false;
  // Predict Ĉ_M at this input after the step; keep its least eigenvalue ≥ pd_floor, or
  // (invertible) its determinant away from 0 by the determinant of pd_floor·I.
  // With C_M's model prior the network's part is predicted (its leakage decays only that) and
  // M̂⁻¹ added.
  const int n = this->n(), nm = this->nm();
  const StepTerms& t = terms_;
  double next[kJoints == Eigen::Dynamic ? kCmacMaxOutputs : upper_triangle_size(kJoints)];
  for (int c = 0; c < nm; ++c) {
    const auto k = static_cast<std::size_t>(c);
    next[c] = cm_.predicted_output(c, t.cm_network[k]);
    if (params_.cmac_m_model_prior) next[c] += t.g[k];
  }
  const double floor = params_.pd_floor;
  if (params_.projection == CmacMProjection::invertible) {
    double floor_det = floor;  // det(pd_floor·I) = pd_floorⁿ (ch. 4.1: "not a singular matrix")
    for (int i = 1; i < n; ++i) floor_det *= floor;
    return !(abs_det<Vec>(next, n) >= floor_det);
  }
  return !min_eigenvalue_at_least<Vec>(next, n, floor);
}

template <class Model>
ForwardCmacTraceTerms ForwardCmacT<Model>::trace_terms() const {
  // The learning term's g per column: the model estimate for C_M, C_F's supervision target [E3].
  const StepTerms& t = terms_;
  return ForwardCmacTraceTerms{t.epsilon.data(), t.target.data(), t.y.data(), params_.gains.gamma.data(), nm(), nm() + n(),
                               t.phi_m_sq, t.phi_f_sq, t.rejected};
}

template <class Model>
void ForwardCmacT<Model>::trace_columns(ColumnSink& out) const {
  forward_cmac_trace_columns(out, trace_terms());
}

template <class Model>
void ForwardCmacT<Model>::lap_columns(ColumnSink& out) const {
  forward_cmac_lap_columns(out, cm_, cf_, counts_);
  forward_cmac_term_mean_columns(out, counts_, eta_norm_cm_sum_lap_, learning_norm_cm_sum_lap_,
                                 trained_m_ ? &*trained_m_ : nullptr);
}

template <class Model>
void ForwardCmacT<Model>::start_lap() {
  ++lap_;
  if (trained_m_) trained_m_->start_lap();
  counts_.start_lap(cm_, cf_);
  eta_norm_cm_sum_lap_ = learning_norm_cm_sum_lap_ = 0.0;
}

}  // namespace fdcmac
