#include "fdcmac/sim/recorder.hpp"

#include <algorithm>
#include <cmath>

namespace fdcmac {

std::int64_t traced_rows(const RecorderOptions& options) {
  std::vector<int> laps;
  for (int lap : options.trace_iterations) {
    if (lap >= 1 && lap <= options.iterations && std::find(laps.begin(), laps.end(), lap) == laps.end()) laps.push_back(lap);
  }
  if (options.trace_stride < 1 || options.lap_steps < 1) return 0;
  const std::int64_t stride = options.trace_stride;
  const std::int64_t per_lap = (options.lap_steps + stride - 1) / stride;  // steps 0, k, 2k, … < lap_steps
  return static_cast<std::int64_t>(laps.size()) * per_lap;
}

Recorder::Recorder(const Plant& plant, Controller& controller, const RecorderOptions& options)
    : plant_(plant), controller_(controller), options_(options), plant_columns_(plant) {
  first_second_steps_ = options.dt > 0.0 ? std::llround(1.0 / options.dt) : 0;  // plant steps in 1 s
  if (const auto* learner = dynamic_cast<const ForwardModelSource*>(&controller)) {
    score_ = std::make_unique<ForwardModelScore>(learner->forward_model());
  }
  // Declaration pass: the same writers as every row, on a zero sample; values dropped.
  const JointReference ref{};
  const CartesianReference cart{};
  StepSample zero;
  zero.q = zero.dq = zero.tau = zero.tau_applied = zero.p = Vec2::Zero();
  zero.ref = &ref;
  zero.cart = &cart;
  begin_lap(0);
  lap_sink_.begin_declaration();
  write_lap(lap_sink_);
  lap_sink_.end_row();
  trace_sink_.begin_declaration();
  write_trace(trace_sink_, zero, 0.0);
  trace_sink_.end_row();
  controller.start_lap();
  if (options.iterations > 0) iterations_.reserve_rows(static_cast<std::size_t>(options.iterations));
  trace_.reserve_rows(static_cast<std::size_t>(traced_rows(options)));
}

void Recorder::begin_lap(int iteration) {
  iteration_ = iteration;
  tracing_ = std::find(options_.trace_iterations.begin(), options_.trace_iterations.end(), iteration) !=
             options_.trace_iterations.end();
  samples_ = 0;
  sum_e1_sq_.setZero();
  sum_e2_sq_.setZero();
  sum_tau_sq_.setZero();
  max_tau_.setZero();
  sum_pos_sq_ = max_pos_ = 0.0;
  samples_first_second_ = 0;
  sum_tau_norm_sq_first_second_ = max_tau_norm_ = 0.0;
  if (score_) score_->start_lap();
  plant_columns_.start_lap();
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
  const double tau_sq = s.tau.squaredNorm();
  if (step_in_lap < first_second_steps_) {
    ++samples_first_second_;
    sum_tau_norm_sq_first_second_ += tau_sq;
  }
  max_tau_norm_ = std::max(max_tau_norm_, std::sqrt(tau_sq));
  ++samples_run_;
  sum_tau_norm_sq_run_ += tau_sq;
  plant_columns_.sample(s.tau, s.tau_applied);
  sum_pos_sq_ += pos_err * pos_err;
  max_pos_ = std::max(max_pos_, pos_err);
  if (score_ && control_step) score_->sample(plant_.arm(), s.q, s.dq);

  if (!tracing_ || step_in_lap % options_.trace_stride != 0) return;
  write_trace(trace_sink_, s, pos_err);
  trace_sink_.end_row();
}

void Recorder::write_trace(ColumnSink& out, const StepSample& s, double pos_err) {
  out.put("iteration", "—", "lap, from 1", iteration_);
  out.put("t_s", "s", "time since the start of the run", s.t);
  const char* q = "the true joint angle (with `plant.sensor_noise` the controller sees it plus noise)";
  const char* dq = "the true joint rate";
  out.put("q_1_rad", "rad", q, s.q(0));
  out.put("q_2_rad", "rad", q, s.q(1));
  out.put("dq_1_rad_s", "rad/s", dq, s.dq(0));
  out.put("dq_2_rad_s", "rad/s", dq, s.dq(1));
  out.put("q_des_1_rad", "rad", "reference qd", s.ref->q(0));
  out.put("q_des_2_rad", "rad", "reference qd", s.ref->q(1));
  out.put("dq_des_1_rad_s", "rad/s", "reference q̇d", s.ref->dq(0));
  out.put("dq_des_2_rad_s", "rad/s", "reference q̇d", s.ref->dq(1));
  out.put("ddq_des_1_rad_s2", "rad/s²", "reference q̈d", s.ref->ddq(0));
  out.put("ddq_des_2_rad_s2", "rad/s²", "reference q̈d", s.ref->ddq(1));
  const char* tau = "torque commanded by the controller (held since the last control step); the plant receives it "
                    "unchanged unless `plant.torque_limit` clips it";
  out.put("tau_1_Nm", "N·m", tau, s.tau(0));
  out.put("tau_2_Nm", "N·m", tau, s.tau(1));
  out.put("x_m", "m", "end-effector position p (forward kinematics of the true q)", s.p(0));
  out.put("y_m", "m", "end-effector position p (forward kinematics of the true q)", s.p(1));
  out.put("x_des_m", "m", "end-effector reference pd", s.cart->p(0));
  out.put("y_des_m", "m", "end-effector reference pd", s.cart->p(1));
  out.put("pos_err_m", "m", "end-effector position error ‖p − pd‖", pos_err);
  if (score_) score_->trace_columns(out);
  plant_columns_.trace_columns(out, s.tau_applied, s.disturbance);
  controller_.trace_columns(out);
}

void Recorder::end_lap() {
  write_lap(lap_sink_);
  lap_sink_.end_row();
  controller_.start_lap();
}

void Recorder::write_lap(ColumnSink& out) {
  const double n = samples_ > 0 ? static_cast<double>(samples_) : 1.0;
  out.put("iteration", "—", "lap number, from 1", iteration_);
  out.put("samples", "count",
          "plant steps in the lap's statistics (12 000 at dt = 1 ms; fewer in a lap cut short by divergence)",
          static_cast<double>(samples_));
  const char* e1 = "RMS over the lap of e1 = q − qd per joint (Figs 5.2, 5.5, 5.7, 6.1)";
  const char* e2 = "RMS of e2 = q̇ − q̇d per joint";
  const char* tau = "RMS of τ (commanded) per joint (Fig 6.3)";
  const char* max_tau = "max |τ| (commanded) per joint";
  out.put("rms_q_err_1_rad", "rad", e1, std::sqrt(sum_e1_sq_(0) / n));
  out.put("rms_q_err_2_rad", "rad", e1, std::sqrt(sum_e1_sq_(1) / n));
  out.put("rms_dq_err_1_rad_s", "rad/s", e2, std::sqrt(sum_e2_sq_(0) / n));
  out.put("rms_dq_err_2_rad_s", "rad/s", e2, std::sqrt(sum_e2_sq_(1) / n));
  out.put("rms_tau_1_Nm", "N·m", tau, std::sqrt(sum_tau_sq_(0) / n));
  out.put("rms_tau_2_Nm", "N·m", tau, std::sqrt(sum_tau_sq_(1) / n));
  out.put("max_tau_1_Nm", "N·m", max_tau, max_tau_(0));
  out.put("max_tau_2_Nm", "N·m", max_tau, max_tau_(1));
  const auto rms = [](double sum_sq, std::int64_t count) { return count > 0 ? std::sqrt(sum_sq / static_cast<double>(count)) : 0.0; };
  out.put("rms_tau_norm_first_second_Nm", "N·m",
          "RMS of ‖τ‖ (commanded, both joints) over the lap's first second (its first round(1 s / dt) plant steps): "
          "the transient at the lap's start (C5, Fig 6.3: \"initial torque\")",
          rms(sum_tau_norm_sq_first_second_, samples_first_second_));
  out.put("max_tau_norm_Nm", "N·m", "max over the lap of ‖τ‖ (commanded, both joints)", max_tau_norm_);
  out.put("rms_tau_norm_all_laps_Nm", "N·m", "RMS of ‖τ‖ (commanded, both joints) over every lap so far, from the run's start",
          rms(sum_tau_norm_sq_run_, samples_run_));
  out.put("rms_pos_err_m", "m", "RMS of the end-effector position error ‖p − pd‖ (Figs 5.8, 6.2, 6.5)", std::sqrt(sum_pos_sq_ / n));
  out.put("max_pos_err_m", "m", "max of the end-effector position error ‖p − pd‖", max_pos_);
  if (score_) score_->lap_columns(out);
  plant_columns_.lap_columns(out, n, options_.dt);
  controller_.lap_columns(out);
}

}  // namespace fdcmac
