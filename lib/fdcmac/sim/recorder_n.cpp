// RecorderN (lib/fdcmac/sim/recorder_n.hpp).
#include "fdcmac/sim/recorder_n.hpp"

namespace fdcmac {

RecorderN::RecorderN(int joints, ControllerN& controller, const RecorderOptions& options)
    : RecorderTables(options), controller_(controller), names_(joints), metrics_(joints, first_second_steps(options)),
      e1_(VecX::Zero(joints)), e2_(VecX::Zero(joints)) {
  // Declaration pass on a zero sample, as the two-link Recorder does.
  JointReferenceN ref{VecX::Zero(joints), VecX::Zero(joints), VecX::Zero(joints)};
  StepSampleN zero;
  zero.q = zero.dq = zero.tau = VecX::Zero(joints);
  zero.ref = &ref;
  zero.p = zero.p_des = Eigen::Vector3d::Zero();
  begin_lap(0);
  declare([this](ColumnSink& out) { write_lap(out); }, [&](ColumnSink& out) { write_trace(out, zero, 0.0); });
  controller.start_lap();
  reserve_rows();
}

void RecorderN::begin_lap(int iteration) {
  set_lap(iteration);
  metrics_.reset();
}

void RecorderN::sample(const StepSampleN& s, std::int64_t step_in_lap) {
  const double pos_err = (s.p - s.p_des).norm();
  e1_ = s.q - s.ref->q;  // into workspaces: no temporaries allocated per step
  e2_ = s.dq - s.ref->dq;
  metrics_.sample(e1_, e2_, s.tau, pos_err, step_in_lap);
  if (!traced_step(step_in_lap)) return;
  write_trace(trace_sink_, s, pos_err);
  trace_sink_.end_row();
}

void RecorderN::write_trace(ColumnSink& out, const StepSampleN& s, double pos_err) {
  put_joint_trace(out, names_, iteration_, s.t, s.q, s.dq, s.ref->q, s.ref->dq, s.ref->ddq, s.tau, s.p, s.p_des, pos_err);
  controller_.trace_columns(out);
}

void RecorderN::end_lap() {
  write_lap(lap_sink_);
  lap_sink_.end_row();
  controller_.start_lap();
}

void RecorderN::write_lap(ColumnSink& out) {
  metrics_.write(out, names_, iteration_);
  controller_.lap_columns(out);
}

}  // namespace fdcmac
