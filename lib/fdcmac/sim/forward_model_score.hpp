// How well a forward-dynamics learner's beliefs (ForwardModelViewT) match the true plant, on any
// arm model type: per lap the RMS over control steps of ‖Ĉ_M − M⁻¹‖_F, ‖Ĉ_F − (−M⁻¹(V + G))‖
// and ‖g − M⁻¹‖_F, and in the trace the beliefs beside the truth at the last control step (M⁻¹
// by its upper triangle, n(n+1)/2 columns; −M⁻¹(V + G) by its n entries). The truth is the
// plant's arm as it is at that step (a scheduled payload changes it), at the true (unmeasured)
// state. The two-link truth is Arm's closed form, a chain's an LLᵀ solve of its mass matrix
// (control/small_linalg.hpp).
//
// Instantiated for Arm (forward_model_score_two_link.cpp) and ArmDynamics
// (forward_model_score_serial.cpp); the definitions are in forward_model_score_impl.hpp.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "fdcmac/control/forward_model_view.hpp"
#include "fdcmac/io/column_sink.hpp"
#include "fdcmac/model/arm.hpp"
#include "fdcmac/model/arm_dynamics.hpp"
#include "fdcmac/model/arm_model.hpp"

namespace fdcmac {

template <class Model>
class ForwardModelScoreT {
 public:
  using View = ForwardModelViewT<Model>;
  using Vec = ArmVec<Model>;

  // The view's joint count (its sizes, set by the controller) fixes the columns.
  explicit ForwardModelScoreT(const View& view);

  void start_lap();
  // A control step: the view is fresh; `arm` is the true arm at the true state q, q̇.
  void sample(const Model& arm, const Vec& q, const Vec& dq);
  void lap_columns(ColumnSink& out) const;    // iterations.csv
  void trace_columns(ColumnSink& out) const;  // trace.csv, at the last control step

 private:
  const View& view_;
  int joints_;
  std::int64_t control_samples_ = 0;
  double sum_cm_err_sq_ = 0.0, sum_cf_err_sq_ = 0.0, sum_g_err_sq_ = 0.0;
  typename View::Upper true_minv_;
  typename View::Vec true_f_;
  // Trace column names: M⁻¹ entries `ij` (upper triangle), then C_F entries `k`.
  std::vector<std::string> cmac_minv_names_, true_minv_names_, model_minv_names_;
  std::vector<std::string> cmac_f_names_, true_f_names_, model_f_names_;
};

using ForwardModelScore = ForwardModelScoreT<Arm>;

extern template class ForwardModelScoreT<Arm>;
extern template class ForwardModelScoreT<ArmDynamics>;

}  // namespace fdcmac
