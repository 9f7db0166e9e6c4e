// ForwardModelScoreT's definitions (sim/forward_model_score.hpp), included only by its two
// instantiation units.
#pragma once

#include <cmath>
#include <cstring>
#include <type_traits>

#include <fmt/format.h>

#include "fdcmac/control/small_linalg.hpp"
#include "fdcmac/sim/forward_model_score.hpp"

namespace fdcmac {
namespace forward_model_score_detail {

// ‖X̂ − X‖_F of symmetric matrices stored as their upper triangles: an off-diagonal entry
// counts twice. Two joints: the closed form (11, 12, 22).
inline double symmetric_frobenius(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = a - b;
  return std::sqrt(d(0) * d(0) + 2.0 * d(1) * d(1) + d(2) * d(2));
}
template <class Upper>
double symmetric_frobenius(const Upper& a, const Upper& b, int n) {
  double sum = 0.0;
  for (int i = 0; i < n; ++i) {
    for (int j = i; j < n; ++j) {
      const int c = upper_triangle_index(i, j, n);
      const double d = a(c) - b(c);
      sum += i == j ? d * d : 2.0 * d * d;
    }
  }
  return std::sqrt(sum);
}
inline double symmetric_frobenius(const Eigen::Vector3d& a, const Eigen::Vector3d& b, int /*n*/) {
  return symmetric_frobenius(a, b);
}

// Whether the view's model estimate g is the truth's value bit for bit: the two-link closed
// form of the same coefficients at the same state (the controller's g and the score's truth are
// then one expression of the same inputs). On a chain the controller's product −M⁻¹(V + G) sums
// in another order than the score's, so the score always evaluates its own.
inline bool same_bits(const Vec2& a, const Vec2& b) { return std::memcmp(a.data(), b.data(), sizeof(double) * 2) == 0; }
inline bool view_is_truth(const ForwardModelViewT<Arm>& v, const Arm& arm, const Vec2& q, const Vec2& dq) {
  const Arm* m = v.model;
  return m != nullptr && m->p1() == arm.p1() && m->p2() == arm.p2() && m->p3() == arm.p3() && m->p4() == arm.p4() &&
         m->p5() == arm.p5() && same_bits(v.q, q) && same_bits(v.dq, dq);
}
inline bool view_is_truth(const ForwardModelViewT<ArmDynamics>& /*v*/, const ArmDynamics& /*arm*/, const VecX& /*q*/,
                          const VecX& /*dq*/) {
  return false;
}

inline constexpr const char* kPerKgM2 = "1/(kg·m²)";
inline constexpr const char* kRadS2 = "rad/s²";

}  // namespace forward_model_score_detail

template <class Model>
ForwardModelScoreT<Model>::ForwardModelScoreT(const View& view)
    : view_(view),
      joints_(view.joints()),
      true_minv_(View::Upper::Zero(upper_triangle_size(view.joints()))),
      true_f_(View::Vec::Zero(view.joints())) {
  const int n = joints_;
  for (int i = 0; i < n; ++i) {
    for (int j = i; j < n; ++j) {
      cmac_minv_names_.push_back(fmt::format("cmac_minv_{}{}_per_kg_m2", i + 1, j + 1));
      true_minv_names_.push_back(fmt::format("true_minv_{}{}_per_kg_m2", i + 1, j + 1));
      model_minv_names_.push_back(fmt::format("model_minv_{}{}_per_kg_m2", i + 1, j + 1));
    }
  }
  for (int k = 1; k <= n; ++k) {
    cmac_f_names_.push_back(fmt::format("cmac_f_{}_rad_s2", k));
    true_f_names_.push_back(fmt::format("true_f_{}_rad_s2", k));
    model_f_names_.push_back(fmt::format("model_f_{}_rad_s2", k));
  }
}

template <class Model>
void ForwardModelScoreT<Model>::start_lap() {
  control_samples_ = 0;
  sum_cm_err_sq_ = sum_cf_err_sq_ = sum_g_err_sq_ = 0.0;
}

template <class Model>
void ForwardModelScoreT<Model>::sample(const Model& arm, const Vec& q_true, const Vec& dq_true) {
  using forward_model_score_detail::symmetric_frobenius;
  constexpr int kJoints = ArmTraits<Model>::kJoints;
  const int n = kJoints == Eigen::Dynamic ? joints_ : kJoints;  // a constant on the two-link arm
  if (forward_model_score_detail::view_is_truth(view_, arm, q_true, dq_true)) {
    true_minv_ = view_.model_minv;
    true_f_ = view_.model_f;
  } else {
    // Local copies on the two-link arm, both terms before any member store: the compiler then
    // knows q2 is one value and fuses cos q2 (M⁻¹) and sin q2 (V) into one sincos (same results,
    // one call). A chain reads the state in place (a copy of a VecX allocates).
    using State = std::conditional_t<kJoints == Eigen::Dynamic, const Vec&, const Vec>;
    State q = q_true, dq = dq_true;
    const auto minv = model_inverse_mass_matrix(arm, q);
    const typename View::Vec f = -times(minv, model_bias(arm, q, dq));
    for (int i = 0; i < n; ++i) {
      for (int j = i; j < n; ++j) true_minv_(upper_triangle_index(i, j, n)) = minv(i, j);
    }
    true_f_ = f;
  }
  ++control_samples_;
  const double cm = symmetric_frobenius(view_.cmac_minv, true_minv_, n);
  const double g = symmetric_frobenius(view_.model_minv, true_minv_, n);
  const double cf = (view_.cmac_f - true_f_).norm();
  sum_cm_err_sq_ += cm * cm;
  sum_cf_err_sq_ += cf * cf;
  sum_g_err_sq_ += g * g;
}

template <class Model>
void ForwardModelScoreT<Model>::lap_columns(ColumnSink& out) const {
  using namespace forward_model_score_detail;
  // Names fixed by issue 4 (no unit suffix); units in docs/outputs.md.
  const double nc = control_samples_ > 0 ? static_cast<double>(control_samples_) : 1.0;
  out.put("rms_cmac_m_err", kPerKgM2,
          "RMS over the lap's control steps of ‖Ĉ_M − M⁻¹‖_F (the true plant's M⁻¹ at the true q)",
          std::sqrt(sum_cm_err_sq_ / nc));
  out.put("rms_cmac_f_err", kRadS2, "RMS of ‖Ĉ_F − (−M⁻¹(V + G))‖", std::sqrt(sum_cf_err_sq_ / nc));
  out.put("rms_model_est_err", kPerKgM2, "RMS of ‖g − M⁻¹‖_F, the model estimate's error (Fig 6.4)",
          std::sqrt(sum_g_err_sq_ / nc));
}

template <class Model>
void ForwardModelScoreT<Model>::trace_columns(ColumnSink& out) const {
  using namespace forward_model_score_detail;
  // One column per entry of `v`, in order.
  const auto entries = [&out](const std::vector<std::string>& names, const char* unit, const char* doc, const auto& v) {
    for (std::size_t c = 0; c < names.size(); ++c) out.put(names[c], unit, doc, v(static_cast<Eigen::Index>(c)));
  };
  entries(cmac_minv_names_, kPerKgM2, "Ĉ_M entry (C_M's output)", view_.cmac_minv);
  entries(true_minv_names_, kPerKgM2, "the true plant's M⁻¹ entry at the true q", true_minv_);
  entries(model_minv_names_, kPerKgM2, "the model estimate g1..3 of M⁻¹", view_.model_minv);
  entries(cmac_f_names_, kRadS2, "Ĉ_F (with the model prior: g4,5 + C_F's output)", view_.cmac_f);
  entries(true_f_names_, kRadS2, "the true −M⁻¹(V + G) at the true state (−M⁻¹V without gravity)", true_f_);
  entries(model_f_names_, kRadS2, "the model estimate g4,5 of −M⁻¹(V + G)", view_.model_f);
}

}  // namespace fdcmac
