#include "fdcmac/control/forward_cmac.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "fdcmac/control/lyapunov.hpp"

namespace fdcmac {
namespace {

// Smallest eigenvalue of the symmetric [[a, b], [b, c]].
double min_eigenvalue(double a, double b, double c) {
  const double mean = 0.5 * (a + c);
  const double half_diff = 0.5 * (a - c);
  return mean - std::sqrt(half_diff * half_diff + b * b);
}

// β, ν, γ of columns first … first + n − 1.
NetworkGains network_gains(const ForwardCmacGains& k, int first, int n) {
  NetworkGains g;
  for (int j = 0; j < n; ++j) {
    g.beta[j] = k.beta[first + j];
    g.nu[j] = k.nu[first + j];
    g.gamma[j] = k.gamma[first + j];
  }
  return g;
}

// C_F's gains; the printed sign of eq. 5.2.0.4–5 [E3] is a negative γ4,5.
NetworkGains cmac_f_gains(const ForwardCmacParams& p) {
  NetworkGains g = network_gains(p.gains, 3, 2);
  if (p.cmac_f_supervision == CmacFSupervision::printed_sign) {
    for (double& gamma : g.gamma) gamma = -gamma;
  }
  return g;
}

}  // namespace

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
      cm_(params.cmac_m, 3, "cmac_m", 0, network_gains(params.gains, 0, 3), params.control_period, params.leakage_active_only),
      cf_(params.cmac_f, 2, "cmac_f", 3, cmac_f_gains(params), params.control_period, params.leakage_active_only) {
  const double tc = params.control_period;
  if (!std::isfinite(tc) || tc <= 0.0) throw std::invalid_argument("ForwardCmac: control_period must be > 0");
  if (params.trained_fraction) trained_m_.emplace(cm_.cmac().rows());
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
  cm_.check_robust();
  cf_.check_robust();
  share_ = params.share_activation && params.cmac_m.inputs == params.cmac_f.inputs &&
           same_addressing(params.cmac_m.cmac, params.cmac_f.cmac);
  const Mat4 A = error_dynamics_matrix(params.G1, params.G2);  // [E1]
  P_ = solve_continuous_lyapunov(A, params.lyapunov_q);
  PBt_ = (P_ * error_input_matrix()).transpose();
  if (share_) cf_.share_activation(cm_);
  // Ĉ_M = I and Ĉ_F = 0 at the start (ch. 4.1); with C_M's model prior C_M starts at 0
  // (Ĉ_M = M̂⁻¹).
  const double diagonal = params.cmac_m_model_prior ? 0.0 : 1.0;
  cm_.cmac().set_constant_output(0, diagonal);
  cm_.cmac().set_constant_output(1, 0.0);
  cm_.cmac().set_constant_output(2, diagonal);
  cf_.cmac().set_constant_output(0, 0.0);
  cf_.cmac().set_constant_output(1, 0.0);
}

Vec2 ForwardCmac::compute(const ControlInput& in) {
  cm_.activate(in);
  cf_.activate(in);  // C_M's activation when shared
  double ym[3], yf[2];
  cm_.evaluate(ym);
  cf_.evaluate(yf);
  const Vec2 tau = control_law(in, ym, yf);

  // The weight step of both networks (eq. 2.5.0.19), then the projection of C_M's; none once
  // learning is frozen (controller.learning_until).
  StepTerms& t = terms_;
  const bool learning = params_.learning_until == 0 || lap_ <= params_.learning_until;
  if (learning) {
    cm_.prepare_step(t.z_norm, t.epsilon.data(), t.g.data(), t.y.data());
    cf_.prepare_step(t.z_norm, t.epsilon.data() + 3, t.target.data(), t.y.data() + 3);
    t.in_deadzone = {cm_.in_deadzone(), cf_.in_deadzone()};
    t.emod_nu = {cm_.emod_nu(), cf_.emod_nu()};
    t.phi_m_sq = cm_.phi_squared();
    t.phi_f_sq = cf_.phi_squared();
    // Fig 5.3's C_M norms (trace_terms' columns 0 … 2, whose learning target is g).
    eta_norm_cm_sum_lap_ += eta_term_norm(t.phi_m_sq, t.epsilon.data(), 0, 3);
    learning_norm_cm_sum_lap_ += learning_term_norm(t.phi_m_sq, params_.gains.gamma.data(), t.g.data(), t.y.data(), 0, 3);
    t.rejected = cm_.step_valid() && projection_rejects();
    if (!t.rejected) cm_.apply();  // nothing when a decay factor was invalid
    cf_.apply();
  } else {
    t.rejected = false;
    t.phi_m_sq = t.phi_f_sq = 0.0;  // no weight step acts: the trace's term norms are zero
  }
  counts_.count_step(t.rejected);
  if (trained_m_) trained_m_->visit(cm_.activation(), learning && cm_.step_valid() && !t.rejected);

  non_finite_ = !tau.allFinite() || !std::isfinite(ym[0] + ym[1] + ym[2] + yf[0] + yf[1]);
  return tau;
}

Vec2 ForwardCmac::control_law(const ControlInput& in, const double* ym, const double* yf) {
  StepTerms& t = terms_;
  t.e1 = in.q - in.ref.q;
  t.e2 = in.dq - in.ref.dq;
  Vec4 z;
  z << t.e1, t.e2;

  // Model estimate g [E3]: the nominal model's M⁻¹ and −M⁻¹V (−M⁻¹(V + G) with gravity) at
  // the measured state.
  const Mat2 minv = model_.inverse_mass_matrix(in.q);
  const Vec2 f = -(minv * model_.bias_vector(in.q, in.dq));
  t.g = {minv(0, 0), minv(0, 1), minv(1, 1), f(0), f(1)};
  // C_F's supervision target: g4,5, or the printed +M̂⁻¹V [E3].
  const bool printed_target = params_.cmac_f_supervision == CmacFSupervision::printed_target;
  t.target = printed_target ? std::array<double, 2>{-f(0), -f(1)} : std::array<double, 2>{f(0), f(1)};

  // eq. 7.2.0.15 with u_ND; [E2]: −Ĉ_F, Ĉ_F modelling −M⁻¹V. With the model prior (beyond the
  // thesis) Ĉ_F = g4,5 + the network's output: the network learns only the model's residual.
  const Vec2 cf_out = params_.cmac_f_model_prior ? Vec2(f(0) + yf[0], f(1) + yf[1]) : Vec2(yf[0], yf[1]);
  // Likewise Ĉ_M = M̂⁻¹ + the network's output with C_M's model prior.
  t.cm_network = {ym[0], ym[1], ym[2]};
  const double* cmo = ym;
  double cm_sum[3];
  if (params_.cmac_m_model_prior) {
    for (int j = 0; j < 3; ++j) cm_sum[j] = t.g[static_cast<std::size_t>(j)] + ym[j];
    cmo = cm_sum;
  }
  const Vec2 ddq_ff = params_.feedforward ? in.ref.ddq : Vec2::Zero();
  t.u_w = -cf_out + ddq_ff - params_.G1 * t.e1 - params_.G2 * t.e2;
  t.zPB = PBt_ * z;                                          // [ε4 ε5] = zᵀPB [E9]
  t.u_nd = -params_.alpha * t.u_w.squaredNorm() * t.zPB;    // −α‖u_w‖² BᵀPᵀz
  const Vec2 v = t.u_w + t.u_nd;
  const double det = cmo[0] * cmo[2] - cmo[1] * cmo[1];     // ≠ 0 is kept by the projection (unless `none`)
  t.tau = Vec2(cmo[2] * v(0) - cmo[1] * v(1), -cmo[1] * v(0) + cmo[0] * v(1)) / det;

  // eq. 7.2.0.21–22 [E5]: ε1 = τ1ε4, ε2 = τ2ε4 + τ1ε5, ε3 = τ2ε5.
  const double e4 = t.zPB(0), e5 = t.zPB(1);
  t.epsilon = {t.tau(0) * e4, t.tau(1) * e4 + t.tau(0) * e5, t.tau(1) * e5, e4, e5};
  t.y = {cmo[0], cmo[1], cmo[2], cf_out(0), cf_out(1)};
  t.z_norm = z.norm();

  view_.cmac_minv = Eigen::Vector3d(cmo[0], cmo[1], cmo[2]);
  view_.cmac_f = cf_out;
  view_.model_minv = Eigen::Vector3d(t.g[0], t.g[1], t.g[2]);
  view_.model_f = f;
  return t.tau;
}

bool ForwardCmac::projection_rejects() const {
  if (params_.projection == CmacMProjection::none) return false;
  // Predict Ĉ_M at this input after the step; keep its least eigenvalue ≥ pd_floor, or
  // (invertible) its determinant away from 0 by the determinant of pd_floor·I.
  // With C_M's model prior the network's part is predicted (its leakage decays only that) and
  // M̂⁻¹ added.
  const std::array<double, 3>& y = terms_.cm_network;
  double next0 = cm_.predicted_output(0, y[0]), next1 = cm_.predicted_output(1, y[1]), next2 = cm_.predicted_output(2, y[2]);
  if (params_.cmac_m_model_prior) {
    next0 += terms_.g[0];
    next1 += terms_.g[1];
    next2 += terms_.g[2];
  }
  const double floor = params_.pd_floor;
  if (params_.projection == CmacMProjection::invertible) return !(std::abs(next0 * next2 - next1 * next1) >= floor * floor);
  return !(min_eigenvalue(next0, next1, next2) >= floor);
}

void ForwardCmac::trace_columns(ColumnSink& out) const {
  std::array<double, 5> target;
  forward_cmac_trace_columns(out, trace_terms(target));
}

ForwardCmacTraceTerms ForwardCmac::trace_terms(std::array<double, 5>& target) const {
  // The learning term's g per column: the model estimate for C_M, C_F's supervision target [E3].
  const StepTerms& t = terms_;
  target = {t.g[0], t.g[1], t.g[2], t.target[0], t.target[1]};
  return {t.epsilon.data(), target.data(), t.y.data(), params_.gains.gamma.data(), 3, 5, t.phi_m_sq, t.phi_f_sq, t.rejected};
}

void ForwardCmac::lap_columns(ColumnSink& out) const {
  forward_cmac_lap_columns(out, cm_, cf_, counts_);
  forward_cmac_term_mean_columns(out, counts_, eta_norm_cm_sum_lap_, learning_norm_cm_sum_lap_,
                                 trained_m_ ? &*trained_m_ : nullptr);
}

void ForwardCmac::start_lap() {
  ++lap_;
  if (trained_m_) trained_m_->start_lap();
  counts_.start_lap(cm_, cf_);
  eta_norm_cm_sum_lap_ = learning_norm_cm_sum_lap_ = 0.0;
}

std::optional<std::string> ForwardCmac::fault() const {
  if (non_finite_) return std::string("non-finite CMAC output or torque");
  if (cm_.fault()) return cm_.fault();
  if (cf_.fault()) return cf_.fault();
  return std::nullopt;
}

}  // namespace fdcmac
