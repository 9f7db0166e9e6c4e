#include "fdcmac/sim/forward_model_score.hpp"

#include <cmath>

namespace fdcmac {
namespace {

// ‖X̂ − X‖_F of symmetric 2×2 matrices stored as (11, 12, 22): the off-diagonal counts twice.
double symmetric_frobenius(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = a - b;
  return std::sqrt(d(0) * d(0) + 2.0 * d(1) * d(1) + d(2) * d(2));
}

constexpr const char* kPerKgM2 = "1/(kg·m²)";
constexpr const char* kRadS2 = "rad/s²";

}  // namespace

void ForwardModelScore::start_lap() {
  control_samples_ = 0;
  sum_cm_err_sq_ = sum_cf_err_sq_ = sum_g_err_sq_ = 0.0;
}

void ForwardModelScore::sample(const Arm& arm, const Vec2& q_true, const Vec2& dq_true) {
  // Local copies, both terms before any member store: the compiler then knows q2 is one
  // value and fuses cos q2 (M⁻¹) and sin q2 (V) into one sincos (same results, one call).
  const Vec2 q = q_true, dq = dq_true;
  const Mat2 minv = arm.inverse_mass_matrix(q);
  const Vec2 f = -(minv * arm.bias_vector(q, dq));
  true_minv_ = Eigen::Vector3d(minv(0, 0), minv(0, 1), minv(1, 1));
  true_f_ = f;
  ++control_samples_;
  const double cm = symmetric_frobenius(view_.cmac_minv, true_minv_);
  const double g = symmetric_frobenius(view_.model_minv, true_minv_);
  const double cf = (view_.cmac_f - true_f_).norm();
  sum_cm_err_sq_ += cm * cm;
  sum_cf_err_sq_ += cf * cf;
  sum_g_err_sq_ += g * g;
}

void ForwardModelScore::lap_columns(ColumnSink& out) const {
  // Names fixed by issue 4 (no unit suffix); units in docs/outputs.md.
  const double nc = control_samples_ > 0 ? static_cast<double>(control_samples_) : 1.0;
  out.put("rms_cmac_m_err", kPerKgM2,
          "RMS over the lap's control steps of ‖Ĉ_M − M⁻¹‖_F (the true plant's M⁻¹ at the true q)",
          std::sqrt(sum_cm_err_sq_ / nc));
  out.put("rms_cmac_f_err", kRadS2, "RMS of ‖Ĉ_F − (−M⁻¹(V + G))‖", std::sqrt(sum_cf_err_sq_ / nc));
  out.put("rms_model_est_err", kPerKgM2, "RMS of ‖g − M⁻¹‖_F, the model estimate's error (Fig 6.4)",
          std::sqrt(sum_g_err_sq_ / nc));
}

void ForwardModelScore::trace_columns(ColumnSink& out) const {
  const char* cmac_m = "Ĉ_M entry (C_M's output)";
  const char* true_m = "the true plant's M⁻¹ entry at the true q";
  const char* model_m = "the model estimate g1..3 of M⁻¹";
  out.put("cmac_minv_11_per_kg_m2", kPerKgM2, cmac_m, view_.cmac_minv(0));
  out.put("cmac_minv_12_per_kg_m2", kPerKgM2, cmac_m, view_.cmac_minv(1));
  out.put("cmac_minv_22_per_kg_m2", kPerKgM2, cmac_m, view_.cmac_minv(2));
  out.put("true_minv_11_per_kg_m2", kPerKgM2, true_m, true_minv_(0));
  out.put("true_minv_12_per_kg_m2", kPerKgM2, true_m, true_minv_(1));
  out.put("true_minv_22_per_kg_m2", kPerKgM2, true_m, true_minv_(2));
  out.put("model_minv_11_per_kg_m2", kPerKgM2, model_m, view_.model_minv(0));
  out.put("model_minv_12_per_kg_m2", kPerKgM2, model_m, view_.model_minv(1));
  out.put("model_minv_22_per_kg_m2", kPerKgM2, model_m, view_.model_minv(2));
  const char* cmac_f = "Ĉ_F (with the model prior: g4,5 + C_F's output)";
  const char* true_f = "the true −M⁻¹(V + G) at the true state (−M⁻¹V without gravity)";
  const char* model_f = "the model estimate g4,5 of −M⁻¹(V + G)";
  out.put("cmac_f_1_rad_s2", kRadS2, cmac_f, view_.cmac_f(0));
  out.put("cmac_f_2_rad_s2", kRadS2, cmac_f, view_.cmac_f(1));
  out.put("true_f_1_rad_s2", kRadS2, true_f, true_f_(0));
  out.put("true_f_2_rad_s2", kRadS2, true_f, true_f_(1));
  out.put("model_f_1_rad_s2", kRadS2, model_f, view_.model_f(0));
  out.put("model_f_2_rad_s2", kRadS2, model_f, view_.model_f(1));
}

}  // namespace fdcmac
