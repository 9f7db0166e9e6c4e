// TrackingFailure (lib/fdcmac/experiment/tracking_failure.hpp).
#include "fdcmac/experiment/tracking_failure.hpp"

#include <stdexcept>

namespace fdcmac {

double fail_error_bound(double configured, double reach) { return configured > 0.0 ? configured : 0.5 * reach; }

std::optional<TrackingFailure> tracking_failure(const SimulationResult& sim, double bound) {
  const Table& it = sim.iterations;
  if (sim.status.diverged || it.rows() == 0) return std::nullopt;
  const std::size_t column = it.column("rms_pos_err_m");  // both recorders write it (SPEC §8)
  if (column == it.columns.size()) throw std::logic_error("tracking_failure: the laps have no rms_pos_err_m column");
  const double error = it.at(it.rows() - 1, column);
  if (error <= bound) return std::nullopt;  // a NaN error fails
  return TrackingFailure{static_cast<int>(it.rows()), error, bound};  // one row per lap
}

std::string status_name(const RunStatus& status, const std::optional<TrackingFailure>& failure) {
  if (status.diverged) return "diverged";
  return failure ? "failed" : "ok";
}

}  // namespace fdcmac
