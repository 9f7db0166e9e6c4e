// One run directory <out>/<name>/ (or <out>/<sweep>/<id>/ for a sweep run): the files a run
// writes there, and what makes it complete (docs/outputs.md, docs/sweeps.md).
//
//   config.yaml     the resolved config (re-runnable as is); its FNV-1a hash is the config_hash
//   iterations.csv  one row per lap
//   trace.csv       decimated time trace of the traced laps
//   provenance.json build, machine, command line, times (experiment/provenance.hpp); written
//                   just before summary.json; the one file that differs between identical runs,
//                   never compared and not needed for a run to be complete (older runs lack it)
//   summary.json    version, config hash, status, final-lap metrics, wall time; written last
//
// A run is complete only when its files agree with its summary — a summary alone is not enough
// (issue 12.7: an iterations.csv edited to `x,y` or cut inside a quote must not pass as done):
//   - summary.json is JSON with config_hash equal to the config's, status ok, diverged or failed, and
//     iterations_recorded and final_iteration;
//   - config.yaml hashes to that config_hash;
//   - iterations.csv is RFC 4180 with one cell per column in every row, has
//     iterations_recorded data rows, and its last row is final_iteration: the same columns in
//     the same order, the same numbers (null in JSON for nan or inf in the CSV);
//   - trace.csv is there, with a header, ending in a line break (files are written whole and
//     renamed into place, so a trace is complete or absent; it is not parsed: it is MBs).
#pragma once

#include <string>
#include <vector>

namespace fdcmac {

inline constexpr const char* kConfigFile = "config.yaml";
inline constexpr const char* kIterationsFile = "iterations.csv";
inline constexpr const char* kTraceFile = "trace.csv";
inline constexpr const char* kSummaryFile = "summary.json";
inline constexpr const char* kProvenanceFile = "provenance.json";

// FNV-1a 64-bit hash of a resolved config's text, as 16 hex digits (the config_hash).
std::string config_text_hash(const std::string& yaml_text);

enum class RunState {
  complete,
  missing,  // no summary, or files that do not make a complete run (RunCheck::problem says why)
  stale,    // a summary of a different config
};

struct RunCheck {
  RunState state = RunState::missing;
  std::string problem;                 // missing: why it is not complete; empty when there is no summary
  std::string status;                  // complete: "ok", "diverged" or "failed"
  std::vector<std::string> columns;    // complete: the header of iterations.csv
  std::vector<std::string> final_row;  // complete: its last row, cells as written (empty: no lap)
};

// Reads the run directory `dir` as a run of the config whose config_hash is `hash`. Never throws
// for what it finds there: unreadable or inconsistent files make the run missing, with the reason.
RunCheck check_run(const std::string& dir, const std::string& hash);

// check_run(dir, hash).state
RunState run_state(const std::string& dir, const std::string& hash);

}  // namespace fdcmac
