// What a run records (SPEC §8): one row per lap in `iterations`, and for selected laps a
// decimated time trace in `trace`. Fed by the simulator; knows the true plant so it can score
// a learning controller's beliefs (ForwardModelView) against the real M⁻¹ and −M⁻¹(V + G) of
// the arm as it is at that step (a scheduled payload changes it). Columns for the plant options
// (applied torque and saturation time, disturbance, carried payload) appear only when the
// option is on, so a thesis run's files are unchanged.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fdcmac/model/plant.hpp"
#include "fdcmac/control/controller.hpp"
#include "fdcmac/io/table.hpp"

namespace fdcmac {

struct RecorderOptions {
  std::vector<int> trace_iterations;  // 1-based laps to trace
  int trace_stride = 10;              // keep every k-th plant step of a traced lap
  double dt = 0.0;                    // s, plant step (set by the simulator; converts step counts to time)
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

class Recorder {
 public:
  Recorder(const Plant& plant, Controller& controller, const RecorderOptions& options);

  void begin_lap(int iteration);  // 1-based
  // `control_step`: the torque was computed at this sample (the controller's view is fresh).
  void sample(const StepSample& s, int step_in_lap, bool control_step);
  void end_lap();

  Table& iterations() { return iterations_; }
  Table& trace() { return trace_; }

 private:
  const Plant& plant_;
  Controller& controller_;
  RecorderOptions options_;
  bool learning_ = false;
  bool saturates_ = false, disturbed_ = false, scheduled_ = false;
  std::size_t signal_count_ = 0;
  std::size_t lap_column_count_ = 0;
  bool tracing_ = false;
  int iteration_ = 0;

  // lap accumulators
  std::int64_t samples_ = 0;
  std::int64_t control_samples_ = 0;
  Vec2 sum_e1_sq_, sum_e2_sq_, sum_tau_sq_, max_tau_;
  Vec2 sum_tau_applied_sq_, saturated_steps_;
  double sum_pos_sq_ = 0.0, max_pos_ = 0.0;
  double sum_cm_err_sq_ = 0.0, sum_cf_err_sq_ = 0.0, sum_g_err_sq_ = 0.0;

  // true forward-model terms at the last control sample (for the trace)
  Eigen::Vector3d true_minv_ = Eigen::Vector3d::Zero();
  Vec2 true_f_ = Vec2::Zero();

  std::vector<double> row_;
  Table iterations_;
  Table trace_;
};

}  // namespace fdcmac
