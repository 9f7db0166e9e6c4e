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
    : RecorderTables(options), plant_(plant), controller_(controller), plant_columns_(plant) {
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
  declare([this](ColumnSink& out) { write_lap(out); }, [&](ColumnSink& out) { write_trace(out, zero, 0.0); });
  controller.start_lap();
  reserve_rows();
}

void Recorder::begin_lap(int iteration) {
  set_lap(iteration);
  metrics_.reset();
  if (score_) score_->start_lap();
  plant_columns_.start_lap();
}

void Recorder::sample(const StepSample& s, int step_in_lap, bool control_step) {
  const Vec2 e1 = s.q - s.ref->q;
  const Vec2 e2 = s.dq - s.ref->dq;
  const double pos_err = (s.p - s.cart->p).norm();
  metrics_.sample(e1, e2, s.tau, pos_err);
  plant_columns_.sample(s.tau, s.tau_applied);
  if (score_ && control_step) score_->sample(plant_.arm(), s.q, s.dq);

  if (!traced_step(step_in_lap)) return;
  write_trace(trace_sink_, s, pos_err);
  trace_sink_.end_row();
}

void Recorder::write_trace(ColumnSink& out, const StepSample& s, double pos_err) {
  put_joint_trace(out, names_, iteration_, s.t, s.q, s.dq, s.ref->q, s.ref->dq, s.ref->ddq, s.tau, s.p, s.cart->p, pos_err);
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
  metrics_.write(out, names_, iteration_);
  const double n = metrics_.count();
  if (score_) score_->lap_columns(out);
  plant_columns_.lap_columns(out, n, options_.dt);
  controller_.lap_columns(out);
}

}  // namespace fdcmac
