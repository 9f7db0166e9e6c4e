// A sweep: one experiment file whose `sweep:` block turns it into many runs (docs/sweeps.md).
//
//   sweep:
//     arm.payload: {from: 0, to: 2, step: 0.25}   # range, inclusive end
//     controller.gain: [0.5, 1, 5]                # list of values
//     zip:                                        # lists paired element by element
//       controller.type: [forward_cmac, computed_torque]
//       controller.model: [real, nominal]
//
// Each entry names a config key path (dotted, or nested mappings) exactly as --set does, and
// gives a non-empty list of values or a range {from, to, step} / {from, to, count}. The runs are
// the cartesian product of the entries in the order written, the first entry varying slowest
// (nested loops); a zip group is one factor of the product. Every run's config is the file
// without its sweep block, then the --set overrides, then the run's swept values, each applied
// with YamlDocument::apply_override and the origin "sweep <file>:<line>:<col>" of the value, so a
// bad swept value is reported at its place in the file; every run is validated before any runs.
// The file is parsed once: each run applies its values to a copy of that tree (so planning is
// linear in the runs whatever the length of the value lists).
//
// Range values are from + i·step for i = 0 … round((to − from)/step), which must land on `to`
// within 1e-9 (relative to the largest of |from|, |to|, step); the last value is `to` exactly and
// every value is rounded to the shortest decimal within 1e-9·step of it (so 0.1 steps give 0.3,
// not 0.30000000000000004). Count ranges: from + i·(to − from)/(count − 1), i = 0 … count − 1.
//
// Run id: `label=value` per swept key, joined by ',' (e.g. `payload=1.5,gain=0.5`); the label is
// the key's last component, or its full path when two swept keys share a last component; the
// value is its canonical text (numbers formatted with fmt "{}", so 0.50 → 0.5) with every run of
// characters outside [A-Za-z0-9._-] replaced by '_'. The run's directory is <out>/<name>/<id>/
// and its resolved config's name is <name>_<id> with '=' → '-' and ',' → '_' (a safe name).
#pragma once

#include <cstddef>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/io/yaml_reader.hpp"

namespace fdcmac {

struct SweepValue {
  std::string yaml;    // YAML text handed to apply_override
  std::string text;    // canonical text: fmt "{}" for numbers; used in run ids and sweep.csv
  std::string origin;  // "sweep <file>:<line>:<col>" (or the --set text that supplied it)
};

// One factor of the cartesian product: a single swept key, or one zip group of several keys.
struct SweepAxis {
  std::vector<std::string> keys;                // full key paths
  std::vector<std::vector<SweepValue>> values;  // values[k][i]: value i of keys[k]; equal lengths
  std::size_t size() const { return values.empty() ? 0 : values.front().size(); }
};

struct SweepRun {
  std::size_t index = 0;            // position in sweep order
  std::string id;                   // directory name under <out>/<name>/
  std::vector<std::string> values;  // canonical text per swept key (Sweep::keys order)
  ExperimentConfig config;          // resolved; name = run_name(sweep name, id)
};

struct Sweep {
  std::string name;               // the experiment's name (its `name` key or the file stem)
  std::string source;             // where the experiment came from (file path)
  std::vector<std::string> keys;  // every swept key path, axis by axis
  std::vector<SweepAxis> axes;
  std::vector<SweepRun> runs;
};

// Upper bound on the runs of one sweep, so a typo'd step cannot exhaust memory.
inline constexpr std::size_t kMaxSweepRuns = 1000000;

// Parses a `sweep:` node taken out of `doc` (doc.where() locates its nodes). Throws ConfigError
// naming <file>:<line>:<col> and the sweep key for every malformed entry.
std::vector<SweepAxis> parse_sweep_block(const YamlDocument& doc, const YAML::Node& block);

// Told, every so often while a sweep is expanded, how many of its `total` runs are validated.
using SweepProgress = std::function<void(std::size_t done, std::size_t total)>;

// The experiment in `text` (named `source` in messages, `default_name` when it has no name key)
// with `overrides` applied: nullopt when it has no sweep block, else the expanded sweep with
// every run validated. Throws ConfigError.
std::optional<Sweep> load_sweep_from_string(const std::string& text, const std::string& source,
                                            const std::string& default_name,
                                            const std::vector<std::string>& overrides = {},
                                            const SweepProgress& progress = nullptr);
// Same, reading the file at `path` (default name: default_config_name(path)); the file is read once.
std::optional<Sweep> load_sweep(const std::string& path, const std::vector<std::string>& overrides = {});

// Labels of the swept keys in run ids: leaf names, or full paths where leaves clash.
std::vector<std::string> run_id_labels(const std::vector<std::string>& keys);
// A canonical value text made safe for a directory name.
std::string sanitise_id_part(const std::string& text);
// The resolved config name of run `id` of sweep `name`.
std::string run_name(const std::string& sweep_name, const std::string& id);
// Canonical text of a YAML value: numbers by fmt "{}", other scalars as written, lists as
// "[a, b]", mappings as flow YAML.
std::string canonical_text(const YAML::Node& value);

// The values of a range (see the header comment). Throw std::invalid_argument, with a message
// naming the offending bound, for step <= 0, to < from, a step that does not land on `to`,
// count < 2, from == to with a count, or more than kMaxSweepRuns values.
std::vector<double> range_values(double from, double to, double step);
std::vector<double> count_values(double from, double to, long long count);

}  // namespace fdcmac
