#include "fdcmac/sim/plant_option_columns.hpp"

#include <cmath>

namespace fdcmac {

template <class Model>
PlantOptionColumnsT<Model>::PlantOptionColumnsT(const PlantT<Model>& plant)
    : plant_(plant),
      saturates_(plant.options().saturates()),
      disturbed_(plant.options().disturbance.enabled()),
      scheduled_(plant.options().payload_schedule.enabled()),
      sum_tau_applied_sq_(zero_joints<Vec>(plant.joints())),
      saturated_steps_(zero_joints<Vec>(plant.joints())),
      rms_tau_applied_(joint_column_names("rms_tau_applied_", plant.joints(), "_Nm")),
      saturated_time_(joint_column_names("saturated_time_", plant.joints(), "_s")),
      tau_applied_(joint_column_names("tau_applied_", plant.joints(), "_Nm")),
      tau_dist_(joint_column_names("tau_dist_", plant.joints(), "_Nm")) {}

template <class Model>
void PlantOptionColumnsT<Model>::start_lap() {
  sum_tau_applied_sq_.setZero();
  saturated_steps_.setZero();
}

template <class Model>
void PlantOptionColumnsT<Model>::lap_columns(ColumnSink& out, double samples, double dt) const {
  if (!saturates_) return;
  const char* rms = "RMS of the torque the plant received, sat(τ); `rms_tau_*` stays that of the commanded τ";
  const char* time = "time in the lap during which the commanded |τ_j| exceeded the limit";
  const std::size_t n = rms_tau_applied_.size();
  for (std::size_t j = 0; j < n; ++j) {
    out.put(rms_tau_applied_[j], "N·m", rms, std::sqrt(sum_tau_applied_sq_(static_cast<Eigen::Index>(j)) / samples));
  }
  for (std::size_t j = 0; j < n; ++j) out.put(saturated_time_[j], "s", time, saturated_steps_(static_cast<Eigen::Index>(j)) * dt);
}

template <class Model>
void PlantOptionColumnsT<Model>::trace_columns(ColumnSink& out, const Vec& tau_applied, const Vec& disturbance) const {
  if (saturates_) put_joints(out, tau_applied_, tau_applied, "N·m", "the torque the plant received, sat(τ) (with `plant.torque_limit`)");
  if (disturbed_) put_joints(out, tau_dist_, disturbance, "N·m", "the disturbance torque d(t) at the step (with `plant.disturbance`)");
  if (scheduled_) {
    out.put("carried_payload_kg", "kg", "the payload carried at the step (with `plant.payload_schedule`)", plant_.carried_mass());
  }
}

template class PlantOptionColumnsT<Arm>;
template class PlantOptionColumnsT<ArmDynamics>;

}  // namespace fdcmac
