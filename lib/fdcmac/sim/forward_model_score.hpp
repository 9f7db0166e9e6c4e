// How well a forward-dynamics learner's beliefs (ForwardModelView) match the true plant: per lap
// the RMS over control steps of ‖Ĉ_M − M⁻¹‖_F, ‖Ĉ_F − (−M⁻¹(V + G))‖ and ‖g − M⁻¹‖_F, and in
// the trace the beliefs beside the truth at the last control step. The truth is the plant's arm
// as it is at that step (a scheduled payload changes it), at the true (unmeasured) state.
#pragma once

#include <cstdint>

#include <Eigen/Core>

#include "fdcmac/control/forward_model_view.hpp"
#include "fdcmac/io/column_sink.hpp"
#include "fdcmac/model/arm.hpp"

namespace fdcmac {

class ForwardModelScore {
 public:
  explicit ForwardModelScore(const ForwardModelView& view) : view_(view) {}

  void start_lap();
  // A control step: the view is fresh; `arm` is the true arm at the true state q, q̇.
  void sample(const Arm& arm, const Vec2& q, const Vec2& dq);
  void lap_columns(ColumnSink& out) const;    // iterations.csv
  void trace_columns(ColumnSink& out) const;  // trace.csv, at the last control step

 private:
  const ForwardModelView& view_;
  std::int64_t control_samples_ = 0;
  double sum_cm_err_sq_ = 0.0, sum_cf_err_sq_ = 0.0, sum_g_err_sq_ = 0.0;
  Eigen::Vector3d true_minv_ = Eigen::Vector3d::Zero();
  Vec2 true_f_ = Vec2::Zero();
};

}  // namespace fdcmac
