// The seam between the n-joint simulator and an n-joint control law (issue 15): Controller
// (controller.hpp) with dynamic-size vectors. Same contract: called once per control period,
// the returned torque is held for the period (zero-order hold, SPEC §3); the controller writes
// its own diagnostic columns through ColumnSink.
#pragma once

#include <optional>
#include <string>

#include "fdcmac/io/column_sink.hpp"
#include "fdcmac/model/arm_dynamics.hpp"
#include "fdcmac/task/joint_reference_n.hpp"

namespace fdcmac {

struct ControlInputN {
  double t = 0.0;  // s since the start of the run
  VecX q, dq;      // measured
  JointReferenceN ref;
};

class ControllerN {
 public:
  virtual ~ControllerN() = default;

  virtual VecX compute(const ControlInputN& in) = 0;  // N·m, one per joint

  virtual void trace_columns(ColumnSink& /*out*/) const {}
  virtual void lap_columns(ColumnSink& /*out*/) const {}
  virtual void start_lap() {}
  virtual std::optional<std::string> fault() const { return std::nullopt; }
};

}  // namespace fdcmac
