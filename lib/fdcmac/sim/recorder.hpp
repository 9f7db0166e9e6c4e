// What a run records (SPEC §8): one row per lap in `iterations`, and for selected laps a
// decimated time trace in `trace`. Fed by the simulator. Every column is declared once, where
// its value is written (io/column_sink.hpp): the recorder's own, then those of a forward-model
// learner's score against the true plant (sim/forward_model_score.hpp, when the controller is a
// ForwardModelSource), of the plant options that are on (sim/plant_option_columns.hpp), and the
// controller's. A declaration pass at construction fixes both schemas, so even a run with no
// traced lap writes the trace's header.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "fdcmac/control/controller.hpp"
#include "fdcmac/io/column_sink.hpp"
#include "fdcmac/io/table.hpp"
#include "fdcmac/model/plant.hpp"
#include "fdcmac/task/path.hpp"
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
// Plant steps in a lap's first second, round(1 s / dt) (0 without dt): the torque measures' window.
inline std::int64_t first_second_steps(const RecorderOptions& options) {
  return options.dt > 0.0 ? std::llround(1.0 / options.dt) : 0;
}

// What both recorders (the two-link Recorder, the n-joint RecorderN) keep alike: the options,
// the two tables and their sinks, the lap and whether it is traced, and the declaration pass.
class RecorderTables {
 public:
  RecorderTables(const RecorderTables&) = delete;  // the sinks refer to the tables
  RecorderTables& operator=(const RecorderTables&) = delete;

  Table& iterations() { return iterations_; }
  Table& trace() { return trace_; }
  // The declared columns, with units and doc lines (docs/outputs.md is generated from them).
  const std::vector<ColumnDecl>& iteration_columns() const { return lap_sink_.schema(); }
  const std::vector<ColumnDecl>& trace_columns() const { return trace_sink_.schema(); }

 protected:
  explicit RecorderTables(const RecorderOptions& options) : options_(options) {}
  ~RecorderTables() = default;

  // Sets the lap (1-based; 0 for the declaration pass) and whether it is traced.
  void set_lap(int iteration) {
    iteration_ = iteration;
    tracing_ = std::find(options_.trace_iterations.begin(), options_.trace_iterations.end(), iteration) !=
               options_.trace_iterations.end();
  }
  bool traced_step(std::int64_t step_in_lap) const { return tracing_ && step_in_lap % options_.trace_stride == 0; }
  // The declaration pass: each row writer once, on the sink it fixes the schema of (values dropped).
  template <class LapWriter, class TraceWriter>
  void declare(LapWriter&& write_lap, TraceWriter&& write_trace) {
    lap_sink_.begin_declaration();
    write_lap(lap_sink_);
    lap_sink_.end_row();
    trace_sink_.begin_declaration();
    write_trace(trace_sink_);
    trace_sink_.end_row();
  }
  // Room for every lap's row and every traced row, so no row reallocates.
  void reserve_rows() {
    if (options_.iterations > 0) iterations_.reserve_rows(static_cast<std::size_t>(options_.iterations));
    trace_.reserve_rows(static_cast<std::size_t>(traced_rows(options_)));
  }

  RecorderOptions options_;
  bool tracing_ = false;
  int iteration_ = 0;
  Table iterations_;
  Table trace_;
  ColumnSink lap_sink_{iterations_};
  ColumnSink trace_sink_{trace_};
};

class Recorder final : public RecorderTables {
 public:
  Recorder(const Plant& plant, Controller& controller, const RecorderOptions& options);

  void begin_lap(int iteration);  // 1-based
  // `control_step`: the torque was computed at this sample (the controller's view is fresh).
  void sample(const StepSample& s, int step_in_lap, bool control_step);
  void end_lap();

 private:
  void write_lap(ColumnSink& out);
  void write_trace(ColumnSink& out, const StepSample& s, double pos_err);

  const Plant& plant_;
  Controller& controller_;
  std::unique_ptr<ForwardModelScore> score_;  // null unless the controller is a ForwardModelSource
  PlantOptionColumns plant_columns_;

  JointColumnNames names_{2};
  JointLapMetrics<Vec2> metrics_;  // the lap's joint-space statistics
};

}  // namespace fdcmac
