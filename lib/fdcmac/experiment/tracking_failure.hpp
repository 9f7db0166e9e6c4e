// A run that completes without diverging but does not follow its reference ends with status
// `failed` (issue 28 item 6; docs/outputs.md "Status"):
//   failed  ⇔  not diverged and rms_pos_err_m of the last recorded lap > sim.fail_error (m)
// The default bound is half the arm's reach R (model/arm_reach.hpp; L1 + L2 = 2 m on the thesis's
// arm, so 1 m). Why: the tool and the reference are both within R of joint 1's axis, so their
// distance is at most 2R; a last lap whose RMS error exceeds R/2 left the tool, on average, more
// than half the arm's length from the path — no controller that tracks at all does that, while
// the thesis's worst tracking runs (method 2, computed torque at k = 0.5: up to 0.2 m, SPEC §9)
// stay at a tenth of R. The last lap is judged because it is the run's result: a first lap far
// off that learns its way back is a success. A diverged run stays `diverged` (the simulator
// stopped it). A prismatic joint's travel (the larger of |lower| and |upper| of its limits)
// counts toward the reach; the reach of a prismatic joint without position limits is unbounded,
// and so is the default: give sim.fail_error there.
#pragma once

#include <optional>
#include <string>

#include "fdcmac/sim/simulator.hpp"

namespace fdcmac {

struct TrackingFailure {
  int iteration = 0;         // the lap judged: the last recorded one (1-based)
  double rms_pos_err = 0.0;  // m, its RMS position error
  double bound = 0.0;        // m, sim.fail_error or its default
};

// `configured` (sim.fail_error, 0 when not given) or, when 0, reach / 2.
double fail_error_bound(double configured, double reach);

// The failure of a completed run under `bound`, or none (ok, or diverged).
std::optional<TrackingFailure> tracking_failure(const SimulationResult& sim, double bound);

// "ok", "diverged" or "failed": the status a run directory's summary.json records.
std::string status_name(const RunStatus& status, const std::optional<TrackingFailure>& failure);

}  // namespace fdcmac
