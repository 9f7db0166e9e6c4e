// What a run records (SPEC §8): one row per lap in `iterations`, and for selected laps a
// decimated time trace in `trace`. Fed by the simulator. Every column is declared once, where
// its value is written (io/column_sink.hpp): the recorder's own, then those of a forward-model
// learner's score against the true plant (sim/forward_model_score.hpp, when the controller is a
// ForwardModelSource), of the plant options that are on (sim/plant_option_columns.hpp), and the
// controller's. A declaration pass at construction fixes both schemas, so even a run with no
// traced lap writes the trace's header.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fdcmac/control/controller.hpp"
#include "fdcmac/io/column_sink.hpp"
#include "fdcmac/io/table.hpp"
#include "fdcmac/model/plant.hpp"
#include "fdcmac/sim/forward_model_score.hpp"
#include "fdcmac/sim/joint_metrics.hpp"
#include "fdcmac/sim/plant_option_columns.hpp"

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
struct StepSample {
  double t = 0.0;
  Vec2 q, dq;
  const JointReference* ref = nullptr;
  const CartesianReference* cart = nullptr;
  Vec2 tau;                            // commanded
  Vec2 tau_applied;                    // delivered, sat(τ)
  Vec2 disturbance = Vec2::Zero();     // d(t)
  Vec2 p;  // end-effector position (forward kinematics of q)
};

// Rows of the trace: every `stride`-th of `lap_steps` steps in each distinct traced lap of
// 1..iterations — what the recorder reserves, and nothing per untraced step.
std::int64_t traced_rows(const RecorderOptions& options);

class Recorder {
 public:
  Recorder(const Plant& plant, Controller& controller, const RecorderOptions& options);
  Recorder(const Recorder&) = delete;  // the sinks refer to the tables
  Recorder& operator=(const Recorder&) = delete;

  void begin_lap(int iteration);  // 1-based
  // `control_step`: the torque was computed at this sample (the controller's view is fresh).
  void sample(const StepSample& s, int step_in_lap, bool control_step);
  void end_lap();

  Table& iterations() { return iterations_; }
  Table& trace() { return trace_; }
  // The declared columns, with units and doc lines (docs/outputs.md is generated from them).
  const std::vector<ColumnDecl>& iteration_columns() const { return lap_sink_.schema(); }
  const std::vector<ColumnDecl>& trace_columns() const { return trace_sink_.schema(); }

 private:
  void write_lap(ColumnSink& out);
  void write_trace(ColumnSink& out, const StepSample& s, double pos_err);

  const Plant& plant_;
  Controller& controller_;
  RecorderOptions options_;
  std::unique_ptr<ForwardModelScore> score_;  // null unless the controller is a ForwardModelSource
  PlantOptionColumns plant_columns_;
  bool tracing_ = false;
  int iteration_ = 0;

  JointColumnNames names_{2};
  JointLapMetrics<Vec2> metrics_{2};  // the lap's joint-space statistics

  Table iterations_;
  Table trace_;
  ColumnSink lap_sink_{iterations_};
  ColumnSink trace_sink_{trace_};
};

}  // namespace fdcmac
