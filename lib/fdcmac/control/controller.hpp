// The seam between the simulator and every control law, one for every arm model type
// (model/arm_model.hpp): Controller on the two-link arm (fixed-size vectors), ControllerT<ArmDynamics> on a
// chain (dynamic-size vectors).
//
// Once per control period the simulator hands a controller the measured state and the
// reference and holds the torque it returns for the period (zero-order hold, SPEC §3). A
// controller knows nothing of files: it declares and writes its own diagnostic columns (trace
// and per lap, each with its name, unit, doc line and value in one ColumnSink::put), and the
// simulator's recorder puts them beside its own. A controller that learns the forward dynamics
// also implements ForwardModelSource (forward_model_view.hpp).
#pragma once

#include <optional>
#include <string>
#include <utility>

#include "fdcmac/io/column_sink.hpp"
#include "fdcmac/model/arm_model.hpp"
#include "fdcmac/task/joint_reference.hpp"

namespace fdcmac {

template <class Model>
struct ControlInputT {
  using Vec = ArmVec<Model>;
  double t = 0.0;                    // s since the start of the run
  Vec q = zero_joints<Vec>(0);       // measured, rad
  Vec dq = zero_joints<Vec>(0);      // measured, rad/s
  JointReferenceT<Vec> ref;
};

template <class Model>
class ControllerT {
 public:
  using Vec = ArmVec<Model>;
  virtual ~ControllerT() = default;

  // One control step; may advance internal learning state. Called every Tc. N·m, one per joint.
  virtual Vec compute(const ControlInputT<Model>& in) = 0;

  // Diagnostic signals of the last compute(), written to trace.csv beside the state.
  virtual void trace_columns(ColumnSink& /*out*/) const {}

  // Extra per-lap columns of iterations.csv (e.g. counters), written at the end of every lap;
  // start_lap() then starts the next lap's counts.
  virtual void lap_columns(ColumnSink& /*out*/) const {}
  virtual void start_lap() {}

  // Whether the run must stop (e.g. non-finite weights), checked after every compute(): a flag
  // the law sets in compute(), so the per-step check is one load; fault() says why (nullopt
  // unless faulted; a law may fault without a reason).
  bool faulted() const { return faulted_; }
  std::optional<std::string> fault() const { return faulted_ ? fault_ : std::nullopt; }

 protected:
  // The law found a fault in compute(): the flag, and its reason unless one was given before.
  void set_fault(std::string reason) {
    faulted_ = true;
    if (!fault_) fault_ = std::move(reason);
  }
  bool faulted_ = false;

 private:
  std::optional<std::string> fault_;
};

using ControlInput = ControlInputT<Arm>;
using Controller = ControllerT<Arm>;

}  // namespace fdcmac
