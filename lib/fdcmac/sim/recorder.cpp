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

template <class Model>
RecorderT<Model>::RecorderT(const PlantType& plant, ControllerT<Model>& controller, const RecorderOptions& options)
    : options_(options),
      controller_(controller),
      plant_parts_(plant, controller),
      names_(plant.joints()),
      metrics_(plant.joints(), first_second_steps(options)) {
  // Declaration pass: the same writers as every row, on a zero sample; values dropped.
  const int n = plant.joints();
  const Vec zero = zero_joints<Vec>(n);
  const JointReferenceT<Vec> ref{zero, zero, zero};
  const typename StepSampleT<Model>::Point origin = StepSampleT<Model>::Point::Zero();
  StepSampleT<Model> s;
  s.q = s.dq = s.tau = s.tau_applied = s.disturbance = zero;
  s.ref = &ref;
  s.p = origin;
  s.p_des = &origin;
  begin_lap(0);
  lap_sink_.begin_declaration();
  write_lap(lap_sink_);
  lap_sink_.end_row();
  trace_sink_.begin_declaration();
  write_trace(trace_sink_, s, 0.0);
  trace_sink_.end_row();
  controller.start_lap();
  // Room for every lap's row and every traced row, so no row reallocates.
  if (options_.iterations > 0) iterations_.reserve_rows(static_cast<std::size_t>(options_.iterations));
  trace_.reserve_rows(static_cast<std::size_t>(traced_rows(options_)));
}

template <class Model>
void RecorderT<Model>::begin_lap(int iteration) {
  iteration_ = iteration;
  tracing_ = std::find(options_.trace_iterations.begin(), options_.trace_iterations.end(), iteration) !=
             options_.trace_iterations.end();
  metrics_.reset();
  plant_parts_.start_lap();
}

template <class Model>
void RecorderT<Model>::sample(const StepSampleT<Model>& s, std::int64_t step_in_lap, bool control_step) {
  const double pos_err = (s.p - *s.p_des).norm();
  // e1 = q − qd and e2 = q̇ − q̇d as expressions: evaluated inside the sums, nothing allocated.
  metrics_.sample(s.q - s.ref->q, s.dq - s.ref->dq, s.tau, pos_err, step_in_lap);
  plant_parts_.sample(s, control_step);

  if (!tracing_ || step_in_lap % options_.trace_stride != 0) return;
  write_trace(trace_sink_, s, pos_err);
  trace_sink_.end_row();
}

template <class Model>
void RecorderT<Model>::write_trace(ColumnSink& out, const StepSampleT<Model>& s, double pos_err) {
  put_joint_trace(out, names_, iteration_, s.t, s.q, s.dq, s.ref->q, s.ref->dq, s.ref->ddq, s.tau, s.p, *s.p_des, pos_err);
  plant_parts_.trace_columns(out, s);
  controller_.trace_columns(out);
}

template <class Model>
void RecorderT<Model>::end_lap() {
  write_lap(lap_sink_);
  lap_sink_.end_row();
  controller_.start_lap();
}

template <class Model>
void RecorderT<Model>::write_lap(ColumnSink& out) {
  metrics_.write(out, names_, iteration_);
  plant_parts_.lap_columns(out, metrics_.count(), options_.dt);
  controller_.lap_columns(out);
}

template class RecorderT<Arm>;
template class RecorderT<ArmDynamics>;

}  // namespace fdcmac
