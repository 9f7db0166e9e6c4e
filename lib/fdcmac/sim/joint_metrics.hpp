// JointMetrics: the recorder's joint-space columns for any joint count — one lap's statistics
// (RMS of e1 = q − qd, e2 = q̇ − q̇d and τ per joint, max |τ| per joint, RMS and max of the tool
// position error) and one trace row's state, reference and torque. Shared by the two-link
// Recorder (Vec = Vec2, names and arithmetic exactly as before) and the n-joint RecorderT<ArmDynamics>
// (Vec = VecX), so both write the same columns (docs/outputs.md) the same way. Column names
// number joints from 1 (`q_3_rad`, `rms_tau_6_Nm`); they are built once, not per row.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fdcmac/io/column_sink.hpp"

namespace fdcmac {

// Per-joint column names, made once for a joint count.
struct JointColumnNames {
  explicit JointColumnNames(int n)
      : q(joint_column_names("q_", n, "_rad")),
        dq(joint_column_names("dq_", n, "_rad_s")),
        q_des(joint_column_names("q_des_", n, "_rad")),
        dq_des(joint_column_names("dq_des_", n, "_rad_s")),
        ddq_des(joint_column_names("ddq_des_", n, "_rad_s2")),
        tau(joint_column_names("tau_", n, "_Nm")),
        rms_q_err(joint_column_names("rms_q_err_", n, "_rad")),
        rms_dq_err(joint_column_names("rms_dq_err_", n, "_rad_s")),
        rms_tau(joint_column_names("rms_tau_", n, "_Nm")),
        max_tau(joint_column_names("max_tau_", n, "_Nm")) {}
  std::vector<std::string> q, dq, q_des, dq_des, ddq_des, tau;                 // trace
  std::vector<std::string> rms_q_err, rms_dq_err, rms_tau, max_tau;            // per lap
};

// The tool position's axes: `x_m`, `y_m` (planar) or `x_m`, `y_m`, `z_m`.
inline const char* const kAxisNames[] = {"x_m", "y_m", "z_m"};
inline const char* const kAxisDesNames[] = {"x_des_m", "y_des_m", "z_des_m"};

template <class Vec>
class JointLapMetrics {
 public:
  // `first_second_steps`: plant steps in the lap's first second (round(1 s / dt)).
  JointLapMetrics(int joints, std::int64_t first_second_steps)
      : joints_(joints), first_second_steps_(first_second_steps) {
    reset();
  }

  // Starts a lap (the all-laps torque measure runs on).
  void reset() {
    samples_ = 0;
    sum_e1_sq_ = Vec::Zero(joints_);
    sum_e2_sq_ = Vec::Zero(joints_);
    sum_tau_sq_ = Vec::Zero(joints_);
    max_tau_ = Vec::Zero(joints_);
    sum_pos_sq_ = max_pos_ = 0.0;
    samples_first_second_ = 0;
    sum_tau_norm_sq_first_second_ = max_tau_norm_ = 0.0;
  }

  // e1, e2: per-joint vectors or expressions of them (evaluated here, so nothing is allocated).
  template <class E1, class E2>
  void sample(const E1& e1, const E2& e2, const Vec& tau, double pos_err, std::int64_t step_in_lap) {
    ++samples_;
    sum_e1_sq_ += e1.cwiseAbs2();
    sum_e2_sq_ += e2.cwiseAbs2();
    sum_tau_sq_ += tau.cwiseAbs2();
    max_tau_ = max_tau_.cwiseMax(tau.cwiseAbs());
    const double tau_sq = tau.squaredNorm();
    if (step_in_lap < first_second_steps_) {
      ++samples_first_second_;
      sum_tau_norm_sq_first_second_ += tau_sq;
    }
    max_tau_norm_ = std::max(max_tau_norm_, std::sqrt(tau_sq));
    ++samples_run_;
    sum_tau_norm_sq_run_ += tau_sq;
    sum_pos_sq_ += pos_err * pos_err;
    max_pos_ = std::max(max_pos_, pos_err);
  }

  std::int64_t samples() const { return samples_; }
  // The divisor of every RMS: the samples, or 1 for an empty lap.
  double count() const { return samples_ > 0 ? static_cast<double>(samples_) : 1.0; }

  // `iteration`, `samples`, the per-joint RMS and max columns, the torque measures of C5, then
  // the position error's.
  void write(ColumnSink& out, const JointColumnNames& names, int iteration) const {
    const double n = count();
    out.put("iteration", "—", "lap number, from 1", iteration);
    out.put("samples", "count",
            "plant steps in the lap's statistics (12 000 at dt = 1 ms; fewer in a lap cut short by divergence)",
            static_cast<double>(samples_));
    const char* e1 = "RMS over the lap of e1 = q − qd per joint (Figs 5.2, 5.5, 5.7, 6.1)";
    const char* e2 = "RMS of e2 = q̇ − q̇d per joint";
    const char* tau = "RMS of τ (commanded) per joint (Fig 6.3)";
    const char* max_tau = "max |τ| (commanded) per joint";
    for (int i = 0; i < joints_; ++i) out.put(names.rms_q_err[i], "rad", e1, std::sqrt(sum_e1_sq_(i) / n));
    for (int i = 0; i < joints_; ++i) out.put(names.rms_dq_err[i], "rad/s", e2, std::sqrt(sum_e2_sq_(i) / n));
    for (int i = 0; i < joints_; ++i) out.put(names.rms_tau[i], "N·m", tau, std::sqrt(sum_tau_sq_(i) / n));
    put_joints(out, names.max_tau, max_tau_, "N·m", max_tau);
    const auto rms = [](double sum_sq, std::int64_t count) { return count > 0 ? std::sqrt(sum_sq / static_cast<double>(count)) : 0.0; };
    out.put("rms_tau_norm_first_second_Nm", "N·m",
            "RMS of ‖τ‖ (commanded, all joints) over the lap's first second (its first round(1 s / dt) plant steps): "
            "the transient at the lap's start (C5, Fig 6.3: \"initial torque\")",
            rms(sum_tau_norm_sq_first_second_, samples_first_second_));
    out.put("max_tau_norm_Nm", "N·m", "max over the lap of ‖τ‖ (commanded, all joints)", max_tau_norm_);
    out.put("rms_tau_norm_all_laps_Nm", "N·m", "RMS of ‖τ‖ (commanded, all joints) over every lap so far, from the run's start",
            rms(sum_tau_norm_sq_run_, samples_run_));
    out.put("rms_pos_err_m", "m", "RMS of the end-effector position error ‖p − pd‖ (Figs 5.8, 6.2, 6.5)",
            std::sqrt(sum_pos_sq_ / n));
    out.put("max_pos_err_m", "m", "max of the end-effector position error ‖p − pd‖", max_pos_);
  }

 private:
  int joints_;
  std::int64_t samples_ = 0;
  Vec sum_e1_sq_, sum_e2_sq_, sum_tau_sq_, max_tau_;
  double sum_pos_sq_ = 0.0, max_pos_ = 0.0;
  // Torque measures of C5 (Fig 6.3): ‖τ‖² over the lap's first second, peak ‖τ‖, and ‖τ‖² over
  // every lap so far.
  std::int64_t first_second_steps_ = 0, samples_first_second_ = 0, samples_run_ = 0;
  double sum_tau_norm_sq_first_second_ = 0.0, max_tau_norm_ = 0.0, sum_tau_norm_sq_run_ = 0.0;
};

// One trace row's joint-space part: `iteration`, `t_s`, q, q̇, qd, q̇d, q̈d, τ per joint, the
// tool position p and its reference pd (2 or 3 axes), ‖p − pd‖.
template <class Vec, class Pos>
void put_joint_trace(ColumnSink& out, const JointColumnNames& names, int iteration, double t, const Vec& q,
                     const Vec& dq, const Vec& q_des, const Vec& dq_des, const Vec& ddq_des, const Vec& tau,
                     const Pos& p, const Pos& p_des, double pos_err) {
  out.put("iteration", "—", "lap, from 1", iteration);
  out.put("t_s", "s", "time since the start of the run", t);
  const char* q_doc = "the true joint angle (with `plant.sensor_noise` the controller sees it plus noise)";
  put_joints(out, names.q, q, "rad", q_doc);
  put_joints(out, names.dq, dq, "rad/s", "the true joint rate");
  put_joints(out, names.q_des, q_des, "rad", "reference qd");
  put_joints(out, names.dq_des, dq_des, "rad/s", "reference q̇d");
  put_joints(out, names.ddq_des, ddq_des, "rad/s²", "reference q̈d");
  const char* tau_doc = "torque commanded by the controller (held since the last control step); the plant receives it "
                        "unchanged unless `plant.torque_limit` clips it";
  put_joints(out, names.tau, tau, "N·m", tau_doc);
  for (int a = 0; a < p.size(); ++a) out.put(kAxisNames[a], "m", "end-effector position p (forward kinematics of the true q)", p(a));
  for (int a = 0; a < p.size(); ++a) out.put(kAxisDesNames[a], "m", "end-effector reference pd", p_des(a));
  out.put("pos_err_m", "m", "end-effector position error ‖p − pd‖", pos_err);
}

}  // namespace fdcmac
