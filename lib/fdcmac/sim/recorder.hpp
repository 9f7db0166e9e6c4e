// What a run records (SPEC §8): one row per lap in `iterations`, and for selected laps a
// decimated time trace in `trace`. Fed by the simulator; one recorder for every arm model type
// (model/arm_model.hpp): Recorder on the two-link arm, RecorderT<ArmDynamics> on a chain. Every column is
// declared once, where its value is written (io/column_sink.hpp): the joint-space columns
// (sim/joint_metrics.hpp: per joint, numbered from 1, and the tool position in two or three
// axes), then the parts that need the true plant (PlantRecording: a forward-model learner's
// score against the plant, sim/forward_model_score.hpp, when the controller is a
// ForwardModelSource, and the columns of the plant options that are on,
// sim/plant_option_columns.hpp, and the joints' speed against the description's velocity
// limits, sim/velocity_limit_columns.hpp), then the controller's. A declaration pass at construction fixes
// both schemas, so even a run with no traced lap writes the trace's header.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "fdcmac/control/controller.hpp"
#include "fdcmac/io/column_sink.hpp"
#include "fdcmac/io/table.hpp"
#include "fdcmac/model/arm_model.hpp"
#include "fdcmac/model/plant.hpp"
#include "fdcmac/sim/forward_model_score.hpp"
#include "fdcmac/sim/joint_metrics.hpp"
#include "fdcmac/sim/plant_option_columns.hpp"
#include "fdcmac/sim/velocity_limit_columns.hpp"
#include "fdcmac/task/joint_reference.hpp"

namespace fdcmac {

struct RecorderOptions {
  std::vector<int> trace_iterations;  // 1-based laps to trace
  int trace_stride = 10;              // keep every k-th plant step of a traced lap
  // Set by the simulator:
  double dt = 0.0;                    // s, plant step (converts step counts to time)
  std::int64_t lap_steps = 0;         // plant steps per lap (0: unknown, nothing reserved)
  int iterations = 0;                 // laps in the run
};

// One plant step as the recorder sees it: the state at t, the reference at t, the held torque.
template <class Model>
struct StepSampleT {
  using Vec = ArmVec<Model>;
  using Point = ArmPoint<Model>;
  double t = 0.0;
  Vec q, dq;
  const JointReferenceT<Vec>* ref = nullptr;
  Vec tau;                                 // commanded
  Vec tau_applied;                         // delivered, sat(τ)
  Vec disturbance = zero_joints<Vec>(0);   // d(t)
  Point p;                                 // tool position (forward kinematics of q)
  const Point* p_des = nullptr;            // its reference
};
using StepSample = StepSampleT<Arm>;

// Rows of the trace: every `stride`-th of `lap_steps` steps in each distinct traced lap of
// 1..iterations — what the recorder reserves, and nothing per untraced step.
std::int64_t traced_rows(const RecorderOptions& options);
// Plant steps in a lap's first second, round(1 s / dt) (0 without dt): the torque measures' window.
inline std::int64_t first_second_steps(const RecorderOptions& options) {
  return options.dt > 0.0 ? std::llround(1.0 / options.dt) : 0;
}

// The plant a recorder is built on, per model type.
template <class Model>
struct PlantOf {
  using type = PlantT<Model>;
};

// The forward-model score (sim/forward_model_score), when the controller learns the forward model.
template <class Model>
struct ForwardModelScoreOf {
  using type = ForwardModelScoreT<Model>;
  static std::unique_ptr<type> make(const ControllerT<Model>& controller) {
    const auto* learner = dynamic_cast<const ForwardModelSourceT<Model>*>(&controller);
    return learner ? std::make_unique<type>(learner->forward_model()) : nullptr;
  }
};

// The recorder's parts that need the true plant: the forward-model score (when the controller
// learns the forward model) and the plant-option columns.
template <class Model>
class PlantRecording {
 public:
  using Score = typename ForwardModelScoreOf<Model>::type;
  PlantRecording(const PlantT<Model>& plant, const ControllerT<Model>& controller)
      : plant_(plant), score_(ForwardModelScoreOf<Model>::make(controller)), plant_columns_(plant), velocity_limits_(plant) {}
  void start_lap() {
    if (score_) score_->start_lap();
    plant_columns_.start_lap();
    velocity_limits_.start_lap();
  }
  void sample(const StepSampleT<Model>& s, bool control_step) {
    plant_columns_.sample(s.tau, s.tau_applied);
    velocity_limits_.sample(s.dq);
    if (score_ && control_step) score_->sample(plant_.arm(), s.q, s.dq);
  }
  void trace_columns(ColumnSink& out, const StepSampleT<Model>& s) const {
    if (score_) score_->trace_columns(out);
    plant_columns_.trace_columns(out, s.tau_applied, s.disturbance);
  }
  void lap_columns(ColumnSink& out, double samples, double dt) const {
    if (score_) score_->lap_columns(out);
    plant_columns_.lap_columns(out, samples, dt);
    velocity_limits_.lap_columns(out, dt);
  }

 private:
  const PlantT<Model>& plant_;
  std::unique_ptr<Score> score_;  // null unless the controller is a learner of the forward model
  PlantOptionColumnsT<Model> plant_columns_;
  VelocityLimitColumnsT<Model> velocity_limits_;
};

template <class Model>
class RecorderT {
 public:
  using Vec = ArmVec<Model>;
  using PlantType = typename PlantOf<Model>::type;

  RecorderT(const PlantType& plant, ControllerT<Model>& controller, const RecorderOptions& options);
  RecorderT(const RecorderT&) = delete;  // the sinks refer to the tables
  RecorderT& operator=(const RecorderT&) = delete;

  void begin_lap(int iteration);  // 1-based
  // `control_step`: the torque was computed at this sample (the controller's view is fresh).
  void sample(const StepSampleT<Model>& s, std::int64_t step_in_lap, bool control_step);
  void end_lap();

  Table& iterations() { return iterations_; }
  Table& trace() { return trace_; }
  // The declared columns, with units and doc lines (docs/outputs.md is generated from them).
  const std::vector<ColumnDecl>& iteration_columns() const { return lap_sink_.schema(); }
  const std::vector<ColumnDecl>& trace_columns() const { return trace_sink_.schema(); }

 private:
  void write_lap(ColumnSink& out);
  void write_trace(ColumnSink& out, const StepSampleT<Model>& s, double pos_err);

  RecorderOptions options_;
  bool tracing_ = false;
  int iteration_ = 0;
  Table iterations_;
  Table trace_;
  ColumnSink lap_sink_{iterations_};
  ColumnSink trace_sink_{trace_};
  ControllerT<Model>& controller_;
  PlantRecording<Model> plant_parts_;
  JointColumnNames names_;
  JointLapMetrics<Vec> metrics_;  // the lap's joint-space statistics
};

using Recorder = RecorderT<Arm>;
extern template class RecorderT<Arm>;
extern template class RecorderT<ArmDynamics>;

}  // namespace fdcmac
