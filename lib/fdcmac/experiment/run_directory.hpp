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
//   - status agrees with the divergence record (ok: null; diverged: an object with its lap);
//   - config.yaml parses, and hashes with the copies of the files it references (descriptions,
//     path files) to that config_hash;
//   - iterations.csv is RFC 4180 with one cell per column in every row, has
//     iterations_recorded data rows, and its last row is final_iteration: the same columns in
//     the same order, the same numbers (null in JSON for nan or inf in the CSV);
//   - trace.csv is there, ending in a line break, with the data rows the config and summary
//     imply: every trace_stride-th step of each traced lap (traced_rows); for a run diverged in
//     lap L, all of each traced lap before L and at most one lap's worth in L (the rows of
//     the diverged lap up to the step it stopped). Its lines are counted, not parsed (it is MBs).
//     A run written without a trace (`fdcmac run --no-trace`: provenance.json's run.trace_recorded
//     false) has none and is complete without it, unless the caller requires the trace
//     (TraceRule::required: a --resume without --no-trace redoes it, with its trace).
#pragma once

#include <string>
#include <vector>

namespace fdcmac {

inline constexpr const char* kConfigFile = "config.yaml";
inline constexpr const char* kIterationsFile = "iterations.csv";
inline constexpr const char* kTraceFile = "trace.csv";
inline constexpr const char* kSummaryFile = "summary.json";
inline constexpr const char* kProvenanceFile = "provenance.json";

// FNV-1a 64-bit hash of a resolved config's text, as 16 hex digits.
std::string config_text_hash(const std::string& yaml_text);
// The config_hash of a resolved config's text and the bytes of the files it references, in
// order: config_text_hash(yaml_text) when there are none (so the hash of every config without a
// description or path file is what it always was), else FNV-1a 64 over the text and, per file,
// a NUL, its size in decimal, a NUL and its bytes.
std::string config_content_hash(const std::string& yaml_text, const std::vector<std::string>& files);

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

enum class TraceRule {
  as_written,  // trace.csv, unless provenance.json says the run recorded none
  required,    // trace.csv in every case
};

// Reads the run directory `dir` as a run of the config whose config_hash is `hash`. Never throws
// for what it finds there: unreadable or inconsistent files make the run missing, with the reason.
RunCheck check_run(const std::string& dir, const std::string& hash, TraceRule trace = TraceRule::as_written);

}  // namespace fdcmac
