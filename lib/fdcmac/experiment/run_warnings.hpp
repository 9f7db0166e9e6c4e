// What a completed run's laps show that its status (ok, failed, diverged) does not, said on
// stderr by `fdcmac run` (docs/outputs.md "Warnings"):
//   - CMAC inputs clamped to their domains (`clamped_inputs` > 0): the networks were asked about
//     states outside the cells they have (experiment/cmac_domain_defaults.hpp);
//   - joint speeds beyond the description's velocity limits (`velocity_over_limit_time_s` > 0):
//     the tracking asked more of the motors than their maker allows.
// A single run is judged over all its laps; a sweep over its runs' last laps (the rows of
// sweep.csv, so a --resume that runs nothing says the same), counting the runs that did not
// diverge, since a diverged run's laps are not results.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "fdcmac/io/table.hpp"

namespace fdcmac {

// The warning for a run whose laps clamped CMAC inputs, naming the run, the first such lap and
// its count, and how many laps clamped; none when no lap did or the run has no such column.
std::optional<std::string> cmac_clamp_warning(const std::string& run, const Table& iterations);

// The warning for a run whose joints moved faster than the description allows in some lap: the
// first such lap, its time over and worst ratio, and how many laps; none otherwise.
std::optional<std::string> velocity_limit_warning(const std::string& run, const Table& iterations);

// Both of the above that apply, in that order.
std::vector<std::string> run_warnings(const std::string& run, const Table& iterations);

// The same kinds over a sweep (`sweep_csv` the text of its sweep.csv): one line per kind, with
// how many of the runs that did not diverge show it in their last lap, and the first of them.
std::vector<std::string> sweep_warnings(const std::string& sweep, const std::string& sweep_csv);

}  // namespace fdcmac
