#include "fdcmac/sim/recorder.hpp"

#include <algorithm>
#include <cmath>

namespace fdcmac {
namespace {

// ‖X̂ − X‖_F of symmetric 2×2 matrices stored as (11, 12, 22): the off-diagonal counts twice.
double symmetric_frobenius(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  const Eigen::Vector3d d = a - b;
  return std::sqrt(d(0) * d(0) + 2.0 * d(1) * d(1) + d(2) * d(2));
}

}  // namespace

Recorder::Recorder(const Plant& plant, Controller& controller, const RecorderOptions& options)
    : plant_(plant), controller_(controller), options_(options) {
  learning_ = controller.forward_model() != nullptr;
  saturates_ = plant.options().saturates();
  disturbed_ = plant.options().disturbance.enabled();
  scheduled_ = plant.options().payload_schedule.enabled();
  const std::vector<std::string> signal_names = controller.signal_names();
  const std::vector<std::string> lap_names = controller.lap_column_names();
  signal_count_ = signal_names.size();
  lap_column_count_ = lap_names.size();

  iterations_.columns = {"iteration", "samples",
                         "rms_q_err_1_rad", "rms_q_err_2_rad", "rms_dq_err_1_rad_s", "rms_dq_err_2_rad_s",
                         "rms_tau_1_Nm", "rms_tau_2_Nm", "max_tau_1_Nm", "max_tau_2_Nm",
                         "rms_pos_err_m", "max_pos_err_m"};
  if (learning_) {
    // Names fixed by issue 4; units: M⁻¹ terms in 1/(kg·m²), −M⁻¹V in rad/s² (docs/outputs.md).
    for (const char* c : {"rms_cmac_m_err", "rms_cmac_f_err", "rms_model_est_err"}) iterations_.columns.emplace_back(c);
  }
  if (saturates_) {
    for (const char* c : {"rms_tau_applied_1_Nm", "rms_tau_applied_2_Nm", "saturated_time_1_s", "saturated_time_2_s"}) {
      iterations_.columns.emplace_back(c);
    }
  }
  iterations_.columns.insert(iterations_.columns.end(), lap_names.begin(), lap_names.end());

  trace_.columns = {"iteration", "t_s", "q_1_rad", "q_2_rad", "dq_1_rad_s", "dq_2_rad_s",
                    "q_des_1_rad", "q_des_2_rad", "dq_des_1_rad_s", "dq_des_2_rad_s",
                    "ddq_des_1_rad_s2", "ddq_des_2_rad_s2", "tau_1_Nm", "tau_2_Nm",
                    "x_m", "y_m", "x_des_m", "y_des_m", "pos_err_m"};
  if (learning_) {
    for (const char* c : {"cmac_minv_11_per_kg_m2", "cmac_minv_12_per_kg_m2", "cmac_minv_22_per_kg_m2",
                          "true_minv_11_per_kg_m2", "true_minv_12_per_kg_m2", "true_minv_22_per_kg_m2",
                          "model_minv_11_per_kg_m2", "model_minv_12_per_kg_m2", "model_minv_22_per_kg_m2",
                          "cmac_f_1_rad_s2", "cmac_f_2_rad_s2", "true_f_1_rad_s2", "true_f_2_rad_s2",
                          "model_f_1_rad_s2", "model_f_2_rad_s2"}) {
      trace_.columns.emplace_back(c);
    }
  }
  if (saturates_) for (const char* c : {"tau_applied_1_Nm", "tau_applied_2_Nm"}) trace_.columns.emplace_back(c);
  if (disturbed_) for (const char* c : {"tau_dist_1_Nm", "tau_dist_2_Nm"}) trace_.columns.emplace_back(c);
  if (scheduled_) trace_.columns.emplace_back("carried_payload_kg");
  trace_.columns.insert(trace_.columns.end(), signal_names.begin(), signal_names.end());
  row_.resize(std::max(trace_.columns.size(), iterations_.columns.size()));
}

void Recorder::begin_lap(int iteration) {
  iteration_ = iteration;
  tracing_ = std::find(options_.trace_iterations.begin(), options_.trace_iterations.end(), iteration) !=
             options_.trace_iterations.end();
  samples_ = 0;
  control_samples_ = 0;
  sum_e1_sq_.setZero();
  sum_e2_sq_.setZero();
  sum_tau_sq_.setZero();
  max_tau_.setZero();
  sum_tau_applied_sq_.setZero();
  saturated_steps_.setZero();
  sum_pos_sq_ = max_pos_ = 0.0;
  sum_cm_err_sq_ = sum_cf_err_sq_ = sum_g_err_sq_ = 0.0;
}

void Recorder::sample(const StepSample& s, int step_in_lap, bool control_step) {
  const Vec2 e1 = s.q - s.ref->q;
  const Vec2 e2 = s.dq - s.ref->dq;
  const double pos_err = (s.p - s.cart->p).norm();
  ++samples_;
  sum_e1_sq_ += e1.cwiseAbs2();
  sum_e2_sq_ += e2.cwiseAbs2();
  sum_tau_sq_ += s.tau.cwiseAbs2();
  max_tau_ = max_tau_.cwiseMax(s.tau.cwiseAbs());
  if (saturates_) {
    sum_tau_applied_sq_ += s.tau_applied.cwiseAbs2();
    for (int j = 0; j < 2; ++j) saturated_steps_(j) += s.tau_applied(j) != s.tau(j) ? 1.0 : 0.0;
  }
  sum_pos_sq_ += pos_err * pos_err;
  max_pos_ = std::max(max_pos_, pos_err);

  const ForwardModelView* view = learning_ ? controller_.forward_model() : nullptr;
  if (view != nullptr && control_step) {
    const Arm& arm = plant_.arm();
    // Local copies, both terms before any member store: the compiler then knows q2 is one
    // value and fuses cos q2 (M⁻¹) and sin q2 (V) into one sincos (same results, one call).
    const Vec2 q = s.q, dq = s.dq;
    const Mat2 minv = arm.inverse_mass_matrix(q);
    const Vec2 f = -(minv * arm.bias_vector(q, dq));
    true_minv_ = Eigen::Vector3d(minv(0, 0), minv(0, 1), minv(1, 1));
    true_f_ = f;
    ++control_samples_;
    const double cm = symmetric_frobenius(view->cmac_minv, true_minv_);
    const double g = symmetric_frobenius(view->model_minv, true_minv_);
    const double cf = (view->cmac_f - true_f_).norm();
    sum_cm_err_sq_ += cm * cm;
    sum_cf_err_sq_ += cf * cf;
    sum_g_err_sq_ += g * g;
  }

  if (!tracing_ || step_in_lap % options_.trace_stride != 0) return;
  double* r = row_.data();
  std::size_t k = 0;
  auto put2 = [&](const Vec2& v) { r[k++] = v(0); r[k++] = v(1); };
  r[k++] = iteration_;
  r[k++] = s.t;
  put2(s.q);
  put2(s.dq);
  put2(s.ref->q);
  put2(s.ref->dq);
  put2(s.ref->ddq);
  put2(s.tau);
  put2(s.p);
  put2(s.cart->p);
  r[k++] = pos_err;
  if (view != nullptr) {
    for (int i = 0; i < 3; ++i) r[k++] = view->cmac_minv(i);
    for (int i = 0; i < 3; ++i) r[k++] = true_minv_(i);
    for (int i = 0; i < 3; ++i) r[k++] = view->model_minv(i);
    put2(view->cmac_f);
    put2(true_f_);
    put2(view->model_f);
  }
  if (saturates_) put2(s.tau_applied);
  if (disturbed_) put2(s.disturbance);
  if (scheduled_) r[k++] = plant_.carried_mass();
  controller_.signals(r + k);
  k += signal_count_;
  trace_.values.insert(trace_.values.end(), r, r + k);
}

void Recorder::end_lap() {
  double* r = row_.data();
  std::size_t k = 0;
  const double n = samples_ > 0 ? static_cast<double>(samples_) : 1.0;
  r[k++] = iteration_;
  r[k++] = static_cast<double>(samples_);
  r[k++] = std::sqrt(sum_e1_sq_(0) / n);
  r[k++] = std::sqrt(sum_e1_sq_(1) / n);
  r[k++] = std::sqrt(sum_e2_sq_(0) / n);
  r[k++] = std::sqrt(sum_e2_sq_(1) / n);
  r[k++] = std::sqrt(sum_tau_sq_(0) / n);
  r[k++] = std::sqrt(sum_tau_sq_(1) / n);
  r[k++] = max_tau_(0);
  r[k++] = max_tau_(1);
  r[k++] = std::sqrt(sum_pos_sq_ / n);
  r[k++] = max_pos_;
  if (learning_) {
    const double nc = control_samples_ > 0 ? static_cast<double>(control_samples_) : 1.0;
    r[k++] = std::sqrt(sum_cm_err_sq_ / nc);
    r[k++] = std::sqrt(sum_cf_err_sq_ / nc);
    r[k++] = std::sqrt(sum_g_err_sq_ / nc);
  }
  if (saturates_) {
    r[k++] = std::sqrt(sum_tau_applied_sq_(0) / n);
    r[k++] = std::sqrt(sum_tau_applied_sq_(1) / n);
    r[k++] = saturated_steps_(0) * options_.dt;
    r[k++] = saturated_steps_(1) * options_.dt;
  }
  controller_.lap_values(r + k);
  k += lap_column_count_;
  iterations_.values.insert(iterations_.values.end(), r, r + k);
}

}  // namespace fdcmac
