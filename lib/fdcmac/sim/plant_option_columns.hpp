// The columns the plant options add to a run's record, only while the option is on (so a thesis
// run's files keep their columns): with plant.torque_limit the applied torque sat(τ) and the
// time spent saturated, with plant.disturbance d(t), with plant.payload_schedule the carried mass.
// One set for every arm model type (model/plant.hpp), per joint numbered from 1.
#pragma once

#include <string>
#include <vector>

#include "fdcmac/io/column_sink.hpp"
#include "fdcmac/model/plant.hpp"

namespace fdcmac {

template <class Model>
class PlantOptionColumnsT {
 public:
  using Vec = ArmVec<Model>;
  explicit PlantOptionColumnsT(const PlantT<Model>& plant);

  void start_lap();
  // One plant step under the commanded τ and the delivered sat(τ).
  void sample(const Vec& tau, const Vec& tau_applied) {
    if (!saturates_) return;
    sum_tau_applied_sq_ += tau_applied.cwiseAbs2();
    for (Eigen::Index j = 0; j < tau.size(); ++j) saturated_steps_(j) += tau_applied(j) != tau(j) ? 1.0 : 0.0;
  }
  // iterations.csv: `samples` plant steps of `dt` s in the lap.
  void lap_columns(ColumnSink& out, double samples, double dt) const;
  // trace.csv: the step's sat(τ) and d(t).
  void trace_columns(ColumnSink& out, const Vec& tau_applied, const Vec& disturbance) const;

 private:
  const PlantT<Model>& plant_;
  bool saturates_, disturbed_, scheduled_;
  Vec sum_tau_applied_sq_;
  Vec saturated_steps_;
  // Column names per joint.
  std::vector<std::string> rms_tau_applied_, saturated_time_, tau_applied_, tau_dist_;
};

using PlantOptionColumns = PlantOptionColumnsT<Arm>;
extern template class PlantOptionColumnsT<Arm>;
extern template class PlantOptionColumnsT<ArmDynamics>;

}  // namespace fdcmac
