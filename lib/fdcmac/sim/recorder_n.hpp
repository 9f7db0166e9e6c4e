// RecorderN: what an n-joint run records — the same per-lap and trace columns as the two-link
// Recorder (sim/joint_metrics.hpp: per joint, numbered from 1, and the tool position in three
// axes, its reference being the tool position of qd), then the controller's own columns.
#pragma once

#include <cstdint>

#include "fdcmac/control/controller.hpp"
#include "fdcmac/io/column_sink.hpp"
#include "fdcmac/io/table.hpp"
#include "fdcmac/sim/joint_metrics.hpp"
#include "fdcmac/sim/recorder.hpp"

namespace fdcmac {

// One plant step of an n-joint run as the recorder sees it.
struct StepSampleN {
  double t = 0.0;
  VecX q, dq;
  const JointReferenceN* ref = nullptr;
  VecX tau;                  // commanded, held
  Eigen::Vector3d p, p_des;  // tool position at q and at qd
};

class RecorderN final : public RecorderTables {
 public:
  RecorderN(int joints, ControllerN& controller, const RecorderOptions& options);

  void begin_lap(int iteration);  // 1-based
  void sample(const StepSampleN& s, std::int64_t step_in_lap);
  void end_lap();

 private:
  void write_lap(ColumnSink& out);
  void write_trace(ColumnSink& out, const StepSampleN& s, double pos_err);

  ControllerN& controller_;
  JointColumnNames names_;
  JointLapMetrics<VecX> metrics_;
  VecX e1_, e2_;  // q − qd, q̇ − q̇d of the sample
};

}  // namespace fdcmac
