// The columns the plant options add to a run's record, only while the option is on (so a thesis
// run's files keep their columns): with plant.torque_limit the applied torque sat(τ) and the
// time spent saturated, with plant.disturbance d(t), with plant.payload_schedule the carried mass.
#pragma once

#include "fdcmac/io/column_sink.hpp"
#include "fdcmac/model/plant.hpp"

namespace fdcmac {

class PlantOptionColumns {
 public:
  explicit PlantOptionColumns(const Plant& plant);

  void start_lap();
  // One plant step under the commanded τ and the delivered sat(τ).
  void sample(const Vec2& tau, const Vec2& tau_applied) {
    if (!saturates_) return;
    sum_tau_applied_sq_ += tau_applied.cwiseAbs2();
    for (int j = 0; j < 2; ++j) saturated_steps_(j) += tau_applied(j) != tau(j) ? 1.0 : 0.0;
  }
  // iterations.csv: `samples` plant steps of `dt` s in the lap.
  void lap_columns(ColumnSink& out, double samples, double dt) const;
  // trace.csv: the step's sat(τ) and d(t).
  void trace_columns(ColumnSink& out, const Vec2& tau_applied, const Vec2& disturbance) const;

 private:
  const Plant& plant_;
  bool saturates_, disturbed_, scheduled_;
  Vec2 sum_tau_applied_sq_ = Vec2::Zero();
  Vec2 saturated_steps_ = Vec2::Zero();
};

}  // namespace fdcmac
