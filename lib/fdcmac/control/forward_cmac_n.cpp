#include "fdcmac/control/forward_cmac_n.hpp"

#include <cmath>
#include <stdexcept>

#include <Eigen/Cholesky>
#include <fmt/format.h>

#include "fdcmac/control/forward_cmac.hpp"
#include "fdcmac/control/lyapunov.hpp"

namespace fdcmac {
namespace {

void check_size(const MatX& m, Eigen::Index rows, int joints, const char* what) {
  if (m.rows() != rows || m.cols() != rows) {
    throw std::invalid_argument(fmt::format("ForwardCmacN: {} must be {}x{} for a {}-joint arm, got {}x{}", what, rows, rows, joints,
                                            m.rows(), m.cols()));
  }
}

std::vector<int> signal_indices(const CmacNetworkParamsN& net, int joints, const char* which) {
  std::vector<int> index;
  for (const CmacSignalN& s : net.inputs) {
    if (s.joint < 1 || s.joint > joints) {
      throw std::invalid_argument(fmt::format("ForwardCmacN: {} input '{}' names joint {}, but the arm has {} joints (1 … {})",
                                              which, joint_signal_name(s), s.joint, joints, joints));
    }
    index.push_back(joint_signal_index(s, joints));
  }
  return index;
}

// β, ν, γ of columns first … first + count − 1.
NetworkGains network_gains(const ForwardCmacGainsN& k, int first, int count) {
  NetworkGains g;
  for (int j = 0; j < count; ++j) {
    const auto c = static_cast<std::size_t>(first + j);
    g.beta[static_cast<std::size_t>(j)] = k.beta[c];
    g.nu[static_cast<std::size_t>(j)] = k.nu[c];
    g.gamma[static_cast<std::size_t>(j)] = k.gamma[c];
  }
  return g;
}

void check_joints(int joints) {
  if (joints < 1 || joints > kForwardCmacMaxJoints) {
    throw std::invalid_argument(fmt::format("ForwardCmacN: joints must be 1 … {}, got {}", kForwardCmacMaxJoints, joints));
  }
}

// Fills the defaults of empty members.
ForwardCmacNParams resolved(ForwardCmacNParams p) {
  check_joints(p.joints);
  const int n = p.joints;
  if (p.G1.size() == 0) p.G1 = 0.5 * MatX::Identity(n, n);
  if (p.G2.size() == 0) p.G2 = 0.5 * MatX::Identity(n, n);
  if (p.lyapunov_q.size() == 0) p.lyapunov_q = MatX::Identity(2 * n, 2 * n);
  if (p.gains.beta.empty()) p.gains = method_preset_n(3, n);
  return p;
}

std::unique_ptr<CmacNetwork> make_network(const CmacNetworkParamsN& net, int joints, int outputs, const char* which, int first,
                                          const ForwardCmacNParams& p) {
  NetworkGains gains = network_gains(p.gains, first, outputs);
  // C_F's printed sign of eq. 5.2.0.4–5 [E3] is a negative γ (as ForwardCmac's cmac_f_gains).
  if (first > 0 && p.cmac_f_supervision == CmacFSupervision::printed_sign) {
    for (int j = 0; j < outputs; ++j) gains.gamma[static_cast<std::size_t>(j)] = -gains.gamma[static_cast<std::size_t>(j)];
  }
  return std::make_unique<CmacNetwork>(signal_indices(net, joints, which), net.cmac, net.robust, outputs, which, first, gains,
                                       p.control_period, p.leakage_active_only);
}

}  // namespace

ForwardCmacGainsN method_preset_n(int method, int joints) {
  check_joints(joints);
  const ForwardCmacGains five = method_preset(method);
  ForwardCmacGainsN g;
  const int nm = cmac_m_outputs(joints);
  for (int c = 0; c < nm + joints; ++c) {
    const int preset_column = c < nm ? 0 : 3;  // Table 4.1 is uniform within C_M (1–3) and C_F (4, 5)
    g.beta.push_back(five.beta[static_cast<std::size_t>(preset_column)]);
    g.nu.push_back(five.nu[static_cast<std::size_t>(preset_column)]);
    g.gamma.push_back(five.gamma[static_cast<std::size_t>(preset_column)]);
  }
  return g;
}

CmacNetworkParamsN default_cmac_network_n(int joints) {
  check_joints(joints);
  CmacNetworkParamsN net;
  for (const std::string& name : default_joint_signal_names(joints)) {
    const CmacSignalN s = *parse_joint_signal(name);
    const auto d = default_joint_signal_domain(s, joints);
    net.inputs.push_back(s);
    net.cmac.inputs.push_back(CmacInputDomain{d.first, d.second, 8});  // kDefaultCells (forward_cmac_config.hpp)
  }
  net.cmac.layers = 16;
  net.cmac.table_size = std::size_t{1} << 16;
  return net;
}

ForwardCmacN::ForwardCmacN(std::shared_ptr<const ArmDynamics> model, const ForwardCmacNParams& params)
    : model_(std::move(model)), params_(resolved(params)), n_(params_.joints), nm_(cmac_m_outputs(n_)) {
  const ForwardCmacNParams& p = params_;
  if (model_ == nullptr) throw std::invalid_argument("ForwardCmacN: no model");
  if (model_->joints() != n_) {
    throw std::invalid_argument(fmt::format("ForwardCmacN: the model ({}) has {} joints, the controller {}", model_->source(),
                                            model_->joints(), n_));
  }
  check_size(p.G1, n_, n_, "G1");
  check_size(p.G2, n_, n_, "G2");
  check_size(p.lyapunov_q, 2 * n_, n_, "lyapunov_q");
  const auto columns = static_cast<std::size_t>(nm_ + n_);
  if (p.gains.beta.size() != columns || p.gains.nu.size() != columns || p.gains.gamma.size() != columns) {
    throw std::invalid_argument(fmt::format("ForwardCmacN: beta, nu, gamma need {} columns each (n(n+1)/2 + n for n = {})",
                                            columns, n_));
  }
  const double tc = p.control_period;
  if (!std::isfinite(tc) || tc <= 0.0) throw std::invalid_argument("ForwardCmacN: control_period must be > 0");
  if (!std::isfinite(p.alpha) || p.alpha < 0.0) throw std::invalid_argument("ForwardCmacN: alpha must be >= 0");
  if (!std::isfinite(p.pd_floor) || p.pd_floor <= 0.0) throw std::invalid_argument("ForwardCmacN: pd_floor must be > 0");
  for (std::size_t i = 0; i < columns; ++i) {
    const double b = p.gains.beta[i], v = p.gains.nu[i], g = p.gains.gamma[i];
    if (!(b >= 0.0) || !(v >= 0.0) || !(g >= 0.0) || !std::isfinite(b * v * g + b + v + g)) {
      throw std::invalid_argument(fmt::format("ForwardCmacN: beta, nu, gamma[{}] must be finite and >= 0", i + 1));
    }
    if (tc * b * v >= 1.0) {
      throw std::invalid_argument(fmt::format("ForwardCmacN: Tc·beta·nu[{}] = {} must be < 1 (the Euler leakage step)", i + 1, tc * b * v));
    }
  }
  cm_ = make_network(p.cmac_m, n_, nm_, "cmac_m", 0, p);
  cf_ = make_network(p.cmac_f, n_, n_, "cmac_f", nm_, p);
  cm_->check_robust();
  cf_->check_robust();
  share_ = p.share_activation && p.cmac_m.inputs == p.cmac_f.inputs && same_addressing(p.cmac_m.cmac, p.cmac_f.cmac);
  if (share_) cf_->share_activation(*cm_);

  G1_ = p.G1;
  G2_ = p.G2;
  P_ = solve_continuous_lyapunov(error_dynamics_matrix_n(p.G1, p.G2), p.lyapunov_q);  // [E1]
  PBt_ = (P_ * error_input_matrix(n_)).transpose();

  // Ĉ_M = I and Ĉ_F = 0 at the start (ch. 4.1); with C_M's model prior C_M starts at 0, so
  // Ĉ_M starts at M̂⁻¹.
  const double diagonal = p.cmac_m_model_prior ? 0.0 : 1.0;
  for (int i = 0; i < n_; ++i) {
    for (int j = i; j < n_; ++j) cm_->cmac().set_constant_output(upper_triangle_index(i, j, n_), i == j ? diagonal : 0.0);
    cf_->cmac().set_constant_output(i, 0.0);
  }
  if (p.trained_fraction) trained_m_.emplace(cm_->cmac().rows());
  terms_.epsilon.assign(columns, 0.0);
  terms_.g.assign(columns, 0.0);
  terms_.y.assign(columns, 0.0);
  terms_.target.assign(columns, 0.0);
  terms_.cm_network.assign(static_cast<std::size_t>(nm_), 0.0);
}

VecX ForwardCmacN::compute(const ControlInputN& in) {
  if (in.q.size() != n_ || in.dq.size() != n_ || in.ref.q.size() != n_ || in.ref.dq.size() != n_ || in.ref.ddq.size() != n_) {
    throw std::invalid_argument(fmt::format("ForwardCmacN: a {}-joint controller got a state or reference of another size", n_));
  }
  double signals[kCmacSignalKinds * kForwardCmacMaxJoints];
  joint_signal_values(in, signals);
  cm_->activate_signals(signals);
  cf_->activate_signals(signals);  // C_M's activation when shared
  double ym[kCmacMaxOutputs], yf[kCmacMaxOutputs];
  cm_->evaluate(ym);
  cf_->evaluate(yf);
  const VecJ tau = control_law(in, ym, yf);

  // The weight step of both networks, then the projection of C_M's; none once learning is
  // frozen (learning_until), as in ForwardCmac.
  StepTerms& t = terms_;
  const bool learning = params_.learning_until == 0 || lap_ <= params_.learning_until;
  if (learning) {
    cm_->prepare_step(t.z_norm, t.epsilon.data(), t.target.data(), t.y.data());
    cf_->prepare_step(t.z_norm, t.epsilon.data() + nm_, t.target.data() + nm_, t.y.data() + nm_);
    t.phi_m_sq = cm_->phi_squared();
    t.phi_f_sq = cf_->phi_squared();
    const ForwardCmacTermNorms norms = forward_cmac_term_norms(trace_terms());
    eta_norm_cm_sum_lap_ += norms.eta_m;
    learning_norm_cm_sum_lap_ += norms.learning_m;
    t.rejected = cm_->step_valid() && projection_rejects();
    if (!t.rejected) cm_->apply();
    cf_->apply();
  } else {
    t.rejected = false;
    t.phi_m_sq = t.phi_f_sq = 0.0;  // no weight step acts: the trace's term norms are zero
  }
  counts_.count_step(t.rejected);
  if (trained_m_) trained_m_->visit(cm_->activation(), learning && cm_->step_valid() && !t.rejected);

  double outputs = 0.0;
  for (int j = 0; j < nm_; ++j) outputs += ym[j];
  for (int j = 0; j < n_; ++j) outputs += yf[j];
  non_finite_ = !tau.allFinite() || !std::isfinite(outputs);
  return tau;
}

VecJ ForwardCmacN::control_law(const ControlInputN& in, const double* ym, const double* yf) {
  StepTerms& t = terms_;
  const int n = n_;
  t.e1 = in.q - in.ref.q;
  t.e2 = in.dq - in.ref.dq;
  Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, 2 * kForwardCmacMaxJoints, 1> z(2 * n);
  z << t.e1, t.e2;

  // Model estimate g [E3]: the nominal model's M⁻¹ and −M⁻¹(V + G) at the measured state.
  MatJ M(n, n);
  VecJ bias(n);
  model_->mass_matrix_into(in.q, M);  // allocation-free forms
  model_->bias_into(in.q, in.dq, bias);
  const Eigen::LLT<MatJ> m_llt(M);
  const MatJ minv = m_llt.solve(MatJ::Identity(n, n));
  const VecJ f = -(minv * bias);
  // C_F's supervision target: g_F, or the printed +M̂⁻¹(V + G) [E3].
  const double target_sign = params_.cmac_f_supervision == CmacFSupervision::printed_target ? -1.0 : 1.0;
  for (int i = 0; i < n; ++i) {
    for (int j = i; j < n; ++j) {
      const auto c = static_cast<std::size_t>(upper_triangle_index(i, j, n));
      t.g[c] = t.target[c] = minv(i, j);
    }
    t.g[static_cast<std::size_t>(nm_ + i)] = f(i);
    t.target[static_cast<std::size_t>(nm_ + i)] = target_sign * f(i);
  }

  VecJ cf_out(n);
  for (int i = 0; i < n; ++i) cf_out(i) = params_.cmac_f_model_prior ? f(i) + yf[i] : yf[i];
  t.u_w = -cf_out - G1_ * t.e1 - G2_ * t.e2;
  if (params_.feedforward) t.u_w += in.ref.ddq;
  t.zPB = PBt_ * z;                                       // ε_F = BᵀPz [E9]
  t.u_nd = -params_.alpha * t.u_w.squaredNorm() * t.zPB;  // −α‖u_w‖² BᵀPz
  // Ĉ_M: C_M's output, plus M̂⁻¹ with the model prior.
  const bool m_prior = params_.cmac_m_model_prior;
  MatJ cm(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = i; j < n; ++j) {
      const int c = upper_triangle_index(i, j, n);
      t.cm_network[static_cast<std::size_t>(c)] = ym[c];
      cm(i, j) = cm(j, i) = m_prior ? minv(i, j) + ym[c] : ym[c];
    }
  }
  t.tau = cm.ldlt().solve(t.u_w + t.u_nd);

  // ∂(ε_Fᵀ Ĉ_M τ)/∂Ĉ_M(i, j) over the upper triangle [E5]: τ_j ε_i + τ_i ε_j off the diagonal.
  for (int i = 0; i < n; ++i) {
    for (int j = i; j < n; ++j) {
      const double e = i == j ? t.tau(i) * t.zPB(i) : t.tau(j) * t.zPB(i) + t.tau(i) * t.zPB(j);
      t.epsilon[static_cast<std::size_t>(upper_triangle_index(i, j, n))] = e;
    }
    t.epsilon[static_cast<std::size_t>(nm_ + i)] = t.zPB(i);
    t.y[static_cast<std::size_t>(nm_ + i)] = cf_out(i);
  }
  for (int i = 0; i < n; ++i) {
    for (int j = i; j < n; ++j) t.y[static_cast<std::size_t>(upper_triangle_index(i, j, n))] = cm(i, j);
  }
  t.z_norm = z.norm();
  return t.tau;
}

bool ForwardCmacN::projection_rejects() const {
  if (params_.projection == CmacMProjection::none) return false;
  // Ĉ_M at this input after the step: the network's predicted output (its leakage decays the
  // network's part only), plus M̂⁻¹ with the model prior.
  const int n = n_;
  const StepTerms& t = terms_;
  MatJ next(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = i; j < n; ++j) {
      const auto c = static_cast<std::size_t>(upper_triangle_index(i, j, n));
      const double prior = params_.cmac_m_model_prior ? t.g[c] : 0.0;
      next(i, j) = next(j, i) = prior + cm_->predicted_output(static_cast<int>(c), t.cm_network[c]);
    }
  }
  if (!next.allFinite()) return true;
  if (params_.projection == CmacMProjection::invertible) {
    // |det Ĉ_M| ≥ det(pd_floor·I) = pd_floorⁿ (ch. 4.1: "not a singular matrix").
    return !(std::abs(next.partialPivLu().determinant()) >= std::pow(params_.pd_floor, n));
  }
  // Accept iff Ĉ_M − pd_floor·I has a Cholesky factor (λ_min > pd_floor).
  next.diagonal().array() -= params_.pd_floor;
  return Eigen::LLT<MatJ>(next).info() != Eigen::Success;
}

ForwardCmacTraceTerms ForwardCmacN::trace_terms() const {
  // The learning term's g per column: the model estimate for C_M, C_F's supervision target [E3].
  const StepTerms& t = terms_;
  return ForwardCmacTraceTerms{t.epsilon.data(), t.target.data(), t.y.data(), params_.gains.gamma.data(), nm_, nm_ + n_,
                               t.phi_m_sq, t.phi_f_sq, t.rejected};
}

void ForwardCmacN::trace_columns(ColumnSink& out) const {
  forward_cmac_trace_columns(out, trace_terms());
}

void ForwardCmacN::lap_columns(ColumnSink& out) const {
  // The two-link controller's columns (ForwardCmac::lap_columns), in its order.
  forward_cmac_lap_columns(out, *cm_, *cf_, counts_);
  forward_cmac_term_mean_columns(out, counts_, eta_norm_cm_sum_lap_, learning_norm_cm_sum_lap_,
                                 trained_m_ ? &*trained_m_ : nullptr);
}

void ForwardCmacN::start_lap() {
  ++lap_;
  if (trained_m_) trained_m_->start_lap();
  counts_.start_lap(*cm_, *cf_);
  eta_norm_cm_sum_lap_ = learning_norm_cm_sum_lap_ = 0.0;
}

std::optional<std::string> ForwardCmacN::fault() const {
  if (non_finite_) return std::string("non-finite CMAC output or torque");
  if (cm_->fault()) return cm_->fault();
  if (cf_->fault()) return cf_->fault();
  return std::nullopt;
}

}  // namespace fdcmac
