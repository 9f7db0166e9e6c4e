#include "fdcmac/sim/plant_option_columns.hpp"

#include <cmath>

namespace fdcmac {

PlantOptionColumns::PlantOptionColumns(const Plant& plant)
    : plant_(plant),
      saturates_(plant.options().saturates()),
      disturbed_(plant.options().disturbance.enabled()),
      scheduled_(plant.options().payload_schedule.enabled()) {}

void PlantOptionColumns::start_lap() {
  sum_tau_applied_sq_.setZero();
  saturated_steps_.setZero();
}

void PlantOptionColumns::lap_columns(ColumnSink& out, double samples, double dt) const {
  if (!saturates_) return;
  const char* rms = "RMS of the torque the plant received, sat(τ); `rms_tau_*` stays that of the commanded τ";
  const char* time = "time in the lap during which the commanded |τ_j| exceeded the limit";
  out.put("rms_tau_applied_1_Nm", "N·m", rms, std::sqrt(sum_tau_applied_sq_(0) / samples));
  out.put("rms_tau_applied_2_Nm", "N·m", rms, std::sqrt(sum_tau_applied_sq_(1) / samples));
  out.put("saturated_time_1_s", "s", time, saturated_steps_(0) * dt);
  out.put("saturated_time_2_s", "s", time, saturated_steps_(1) * dt);
}

void PlantOptionColumns::trace_columns(ColumnSink& out, const Vec2& tau_applied, const Vec2& disturbance) const {
  if (saturates_) {
    const char* doc = "the torque the plant received, sat(τ) (with `plant.torque_limit`)";
    out.put("tau_applied_1_Nm", "N·m", doc, tau_applied(0));
    out.put("tau_applied_2_Nm", "N·m", doc, tau_applied(1));
  }
  if (disturbed_) {
    const char* doc = "the disturbance torque d(t) at the step (with `plant.disturbance`)";
    out.put("tau_dist_1_Nm", "N·m", doc, disturbance(0));
    out.put("tau_dist_2_Nm", "N·m", doc, disturbance(1));
  }
  if (scheduled_) {
    out.put("carried_payload_kg", "kg", "the payload carried at the step (with `plant.payload_schedule`)", plant_.carried_mass());
  }
}

}  // namespace fdcmac
