#include "fdcmac/experiment/sweep.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <utility>

#include <fmt/format.h>

namespace fdcmac {
namespace {

// A directory name must stay well inside NAME_MAX (255 bytes on Linux file systems).
constexpr std::size_t kMaxIdLength = 200;
// Runs between two progress reports while a sweep is expanded.
constexpr std::size_t kProgressEvery = 16;

const std::vector<std::string> kRangeKeys{"from", "to", "step", "count"};

[[noreturn]] void fail_at(const YamlDocument& doc, const std::string& path, const YAML::Node& node,
                          const std::string& message) {
  throw ConfigError(fmt::format("{}: {}: {}", doc.where(path, node), path, message));
}

std::string emit_flow(const YAML::Node& node) {
  YAML::Emitter out;
  out << YAML::Flow << node;
  return out.c_str();
}

bool valid_key_component(const std::string& part) {
  return !part.empty() && std::all_of(part.begin(), part.end(), [](char ch) {
    return std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-';
  });
}

// True when `a` equals `b` or is a whole-component prefix of it (controller ⊂ controller.gain).
bool path_covers(const std::string& a, const std::string& b) {
  return a == b || (b.size() > a.size() && b.compare(0, a.size(), a) == 0 && b[a.size()] == '.');
}

// Shortest decimal within `tolerance` of v, so that 0 + 3·0.1 is written (and applied) as 0.3.
double snap(double v, double tolerance) {
  for (int digits = 1; digits <= 17; ++digits) {
    const double candidate = std::strtod(fmt::format("{:.{}g}", v, digits).c_str(), nullptr);
    if (std::abs(candidate - v) <= tolerance) return candidate;
  }
  return v;
}

// One swept key as read from the block, before it becomes (part of) an axis.
struct Entry {
  std::string key;        // full config key path
  std::string yaml_path;  // where it sits in the document, e.g. sweep.zip.controller.type
  YAML::Node node;        // its value (list or range), for positions
  std::vector<SweepValue> values;
};

class BlockParser {
 public:
  explicit BlockParser(const YamlDocument& doc) : doc_(doc) {}

  std::vector<SweepAxis> parse(const YAML::Node& block) {
    if (block.IsNull() || (block.IsMap() && block.size() == 0)) {
      fail_at(doc_, "sweep", block, "expected at least one key to sweep, e.g. controller.gain: [0.5, 5]");
    }
    if (!block.IsMap()) {
      fail_at(doc_, "sweep", block, "expected a mapping of key paths to lists or ranges, e.g. controller.gain: [0.5, 5]");
    }
    std::vector<SweepAxis> axes;
    std::vector<Entry> all;
    for (const auto& kv : block) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("<complex key>");
      YAML::Node value;
      value.reset(kv.second);
      if (key == "zip") {
        for (auto& group : zip_groups(value)) {
          SweepAxis axis;
          for (auto& e : group) {
            axis.keys.push_back(e.key);
            axis.values.push_back(e.values);
            all.push_back(e);
          }
          axes.push_back(std::move(axis));
        }
        continue;
      }
      std::vector<Entry> entries;
      if (key == "repeat" || (key == "seed" && is_replicate_count(value))) {
        entries.push_back(replicate_entry(block, key, value));
      } else {
        entry(key, kv.first, value, "sweep." + key, entries);
      }
      for (auto& e : entries) {
        all.push_back(e);
        axes.push_back(SweepAxis{{e.key}, {std::move(e.values)}});
      }
    }
    check_keys(all);
    return axes;
  }

 private:
  // `key` (a key path so far) with `value`: a list, a range, or a mapping of deeper keys.
  // In a zip group a list may repeat a value (the tuples must differ, checked by the group).
  void entry(const std::string& key, const YAML::Node& key_node, const YAML::Node& value,
             const std::string& yaml_path, std::vector<Entry>& out, bool in_zip = false) {
    for (const auto& part : split_key_path(key)) {
      if (!valid_key_component(part)) {
        fail_at(doc_, yaml_path, key_node, fmt::format("expected a config key path such as controller.gain, got '{}'", key));
      }
    }
    if (value.IsSequence()) {
      out.push_back(list_entry(key, value, yaml_path, !in_zip));
      return;
    }
    if (value.IsMap() && value.size() > 0) {
      const bool is_range = std::any_of(kRangeKeys.begin(), kRangeKeys.end(),
                                        [&](const std::string& k) { return value[k].IsDefined(); });
      if (is_range) {
        out.push_back(range_entry(key, value, yaml_path));
        return;
      }
      for (const auto& kv : value) {  // nested form: controller: {gain: [...]}
        const std::string sub = kv.first.IsScalar() ? kv.first.Scalar() : std::string("<complex key>");
        YAML::Node v;
        v.reset(kv.second);
        entry(key + "." + sub, kv.first, v, yaml_path + "." + sub, out, in_zip);
      }
      return;
    }
    fail_at(doc_, yaml_path, value,
            fmt::format("expected a list of values or a range {{from, to, step}} or {{from, to, count}}, got {}{}",
                        value.IsScalar() ? fmt::format("'{}'", value.Scalar()) : std::string("nothing"),
                        value.IsScalar() ? " (one value is not a sweep: set it outside the sweep block)" : ""));
  }

  Entry list_entry(const std::string& key, const YAML::Node& list, const std::string& yaml_path, bool unique) {
    Entry e{key, yaml_path, list, {}};
    if (list.size() == 0) fail_at(doc_, yaml_path, list, "expected a non-empty list of values, got an empty list");
    std::map<std::string, std::size_t> seen;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const YAML::Node item = list[i];
      const std::string item_path = fmt::format("{}[{}]", yaml_path, i);
      SweepValue v{emit_flow(item), canonical_text(item), "sweep " + doc_.where(item_path, item)};
      auto [it, fresh] = seen.emplace(v.text, i);
      if (!fresh && unique) {
        fail_at(doc_, item_path, item, fmt::format("value {} is listed twice (also as item {}); every run must differ",
                                                   v.text, it->second));
      }
      e.values.push_back(std::move(v));
    }
    return e;
  }

  Entry range_entry(const std::string& key, const YAML::Node& range, const std::string& yaml_path) {
    Entry e{key, yaml_path, range, {}};
    MapReader r(doc_, range, yaml_path);
    if (!r.has("from")) r.fail("from", "a range needs from and to (and step or count)");
    if (!r.has("to")) r.fail("to", "a range needs from and to (and step or count)");
    const double from = r.number("from", 0.0);
    const double to = r.number("to", 0.0);
    const bool has_step = r.has("step");
    const bool has_count = r.has("count");
    if (has_step && has_count) r.fail("count", "give step or count, not both");
    if (!has_step && !has_count) r.fail("step", "a range needs step or count besides from and to");
    std::vector<double> values;
    if (has_step) {
      const double step = r.number("step", 1.0, NumberRange::positive());
      if (to < from) r.fail("to", fmt::format("expected to >= from = {} for a range with a step, got {}", from, to));
      try {
        values = range_values(from, to, step);
      } catch (const std::invalid_argument& ex) {
        r.fail("step", ex.what());
      }
    } else {
      const long long count = r.integer("count", 2, 2, static_cast<long long>(kMaxSweepRuns));
      try {
        values = count_values(from, to, count);
      } catch (const std::invalid_argument& ex) {
        r.fail("count", ex.what());
      }
    }
    r.finish();
    const std::string origin = "sweep " + doc_.where(yaml_path, range);
    for (double v : values) {
      const std::string text = fmt::format("{}", v);
      e.values.push_back(SweepValue{text, text, origin});
    }
    return e;
  }

  // `seed: {count: N}` (a mapping with a count and no from/to) or `repeat: N`: replicates
  // 0 … N−1 of every point, i.e. the top-level key `replicate` swept over them.
  static bool is_replicate_count(const YAML::Node& value) {
    return value.IsMap() && value["count"].IsDefined() && !value["from"].IsDefined() && !value["to"].IsDefined();
  }
  Entry replicate_entry(const YAML::Node& block, const std::string& key, const YAML::Node& value) {
    long long count = 0;
    if (key == "repeat") {
      MapReader r(doc_, block, "sweep");
      count = r.integer("repeat", 1, 1, kMaxReplicates);
    } else {
      MapReader r(doc_, value, "sweep.seed");
      count = r.integer("count", 1, 1, kMaxReplicates);
      r.finish();
    }
    Entry e{"replicate", "sweep." + key, value, {}};
    const std::string origin = "sweep " + doc_.where("sweep." + key, value);
    for (long long i = 0; i < count; ++i) {
      const std::string text = fmt::format("{}", i);
      e.values.push_back(SweepValue{text, text, origin});
    }
    return e;
  }

  std::vector<std::vector<Entry>> zip_groups(const YAML::Node& value) {
    std::vector<std::vector<Entry>> groups;
    if (value.IsMap()) {
      groups.push_back(zip_group(value, "sweep.zip"));
    } else if (value.IsSequence() && value.size() > 0) {
      for (std::size_t g = 0; g < value.size(); ++g) groups.push_back(zip_group(value[g], fmt::format("sweep.zip[{}]", g)));
    } else {
      fail_at(doc_, "sweep.zip", value, "expected a mapping of key paths to lists of equal length (or a list of such mappings)");
    }
    return groups;
  }

  std::vector<Entry> zip_group(const YAML::Node& group, const std::string& yaml_path) {
    if (!group.IsMap() || group.size() == 0) {
      fail_at(doc_, yaml_path, group, "expected a non-empty mapping of key paths to lists of equal length");
    }
    std::vector<Entry> entries;
    for (const auto& kv : group) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("<complex key>");
      if (key == "zip") fail_at(doc_, yaml_path + ".zip", kv.first, "a zip group cannot contain another zip");
      YAML::Node v;
      v.reset(kv.second);
      entry(key, kv.first, v, yaml_path + "." + key, entries, true);
    }
    for (const auto& e : entries) {
      if (e.values.size() != entries.front().values.size()) {
        std::vector<std::string> sizes;
        for (const auto& x : entries) sizes.push_back(fmt::format("{} has {} ({})", x.key, x.values.size(), doc_.where(x.yaml_path, x.node)));
        fail_at(doc_, e.yaml_path, e.node, fmt::format("zip pairs values element by element, so its lists must have "
                                                       "equal lengths: {}", fmt::join(sizes, ", ")));
      }
    }
    std::map<std::vector<std::string>, std::size_t> seen;
    for (std::size_t i = 0; i < entries.front().values.size(); ++i) {
      std::vector<std::string> tuple;
      for (const auto& e : entries) tuple.push_back(e.values[i].text);
      auto [it, fresh] = seen.emplace(tuple, i);
      if (!fresh) {
        fail_at(doc_, yaml_path, group, fmt::format("elements {} and {} of the zipped lists are the same ({}); every run must differ",
                                                    it->second, i, fmt::join(tuple, ", ")));
      }
    }
    return entries;
  }

  void check_keys(const std::vector<Entry>& all) {
    for (std::size_t i = 0; i < all.size(); ++i) {
      const Entry& e = all[i];
      if (path_covers("name", e.key)) {
        fail_at(doc_, e.yaml_path, e.node, "name cannot be swept: each run is named after its swept values");
      }
      if (path_covers("sweep", e.key)) fail_at(doc_, e.yaml_path, e.node, "a sweep block cannot sweep itself");
      for (std::size_t j = 0; j < i; ++j) {
        const Entry& f = all[j];
        if (e.key == f.key) {
          fail_at(doc_, e.yaml_path, e.node, fmt::format("{} is swept twice (also at {})", e.key, doc_.where(f.yaml_path, f.node)));
        }
        if (path_covers(f.key, e.key) || path_covers(e.key, f.key)) {
          fail_at(doc_, e.yaml_path, e.node, fmt::format("{} and {} (at {}) overlap: one contains the other", e.key, f.key,
                                                         doc_.where(f.yaml_path, f.node)));
        }
      }
    }
  }

  const YamlDocument& doc_;
};

// The document of the experiment without its sweep block, after the --set overrides.
YamlDocument base_document(const std::string& text, const std::string& source,
                           const std::vector<std::string>& overrides, YAML::Node* block) {
  YamlDocument doc = YamlDocument::from_string(text, source);
  for (const auto& o : overrides) doc.apply_override(o);
  YAML::Node b = doc.remove_top_level("sweep");
  if (block != nullptr) *block = b;
  return doc;
}

}  // namespace

std::vector<double> range_values(double from, double to, double step) {
  if (!(step > 0.0) || !std::isfinite(step)) throw std::invalid_argument(fmt::format("expected a step > 0, got {}", step));
  if (!std::isfinite(from) || !std::isfinite(to) || to < from) {
    throw std::invalid_argument(fmt::format("expected finite from <= to, got from = {}, to = {}", from, to));
  }
  const double steps = (to - from) / step;
  if (steps + 1.0 > static_cast<double>(kMaxSweepRuns)) {
    throw std::invalid_argument(fmt::format("step {} gives {} values from {} to {}, more than the {} a sweep allows",
                                            step, steps + 1.0, from, to, kMaxSweepRuns));
  }
  const long long n = std::llround(steps);
  const double scale = std::max({std::abs(from), std::abs(to), step});
  const double last = from + static_cast<double>(n) * step;
  if (std::abs(last - to) > 1e-9 * scale) {
    const long long below = static_cast<long long>(std::floor(steps));
    throw std::invalid_argument(fmt::format(
        "step {} does not land on to = {}: from {}, {} steps reach {} and {} reach {} (give a step that divides "
        "to - from, or use count)", step, to, from, below, snap(from + static_cast<double>(below) * step, 1e-9 * step),
        below + 1, snap(from + static_cast<double>(below + 1) * step, 1e-9 * step)));
  }
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(n) + 1);
  for (long long i = 0; i <= n; ++i) {
    out.push_back(i == 0 ? from : i == n ? to : snap(from + static_cast<double>(i) * step, 1e-9 * step));
  }
  return out;
}

std::vector<double> count_values(double from, double to, long long count) {
  if (count < 2 || static_cast<unsigned long long>(count) > kMaxSweepRuns) {
    throw std::invalid_argument(fmt::format("expected a count in [2, {}], got {}", kMaxSweepRuns, count));
  }
  if (!std::isfinite(from) || !std::isfinite(to)) {
    throw std::invalid_argument(fmt::format("expected finite from and to, got from = {}, to = {}", from, to));
  }
  if (from == to) throw std::invalid_argument(fmt::format("from and to are both {}, so all {} values would be equal", from, count));
  const double step = (to - from) / static_cast<double>(count - 1);
  std::vector<double> out;
  out.reserve(static_cast<std::size_t>(count));
  for (long long i = 0; i < count; ++i) {
    out.push_back(i == 0 ? from : i == count - 1 ? to : snap(from + static_cast<double>(i) * step, 1e-9 * std::abs(step)));
  }
  return out;
}

std::string canonical_text(const YAML::Node& value) {
  if (value.IsScalar()) {
    long long whole = 0;
    double number = 0.0;
    if (YAML::convert<long long>::decode(value, whole)) return fmt::format("{}", whole);
    if (YAML::convert<double>::decode(value, number)) return fmt::format("{}", number);
    return value.Scalar();
  }
  if (value.IsSequence()) {
    std::vector<std::string> items;
    for (const auto& item : value) items.push_back(canonical_text(item));
    return fmt::format("[{}]", fmt::join(items, ", "));
  }
  if (value.IsMap()) {
    std::vector<std::string> items;
    for (const auto& kv : value) items.push_back(fmt::format("{}: {}", canonical_text(kv.first), canonical_text(kv.second)));
    return fmt::format("{{{}}}", fmt::join(items, ", "));
  }
  return "null";
}

std::string sanitise_id_part(const std::string& text) {
  std::string out;
  bool replaced = false;
  for (char ch : text) {
    const bool ok = std::isalnum(static_cast<unsigned char>(ch)) || ch == '.' || ch == '_' || ch == '-';
    if (!ok) {
      replaced = true;
      continue;
    }
    if (replaced && !out.empty()) out += '_';  // a run of unsafe characters becomes one '_'
    replaced = false;
    out += ch;
  }
  return out;
}

std::vector<std::string> run_id_labels(const std::vector<std::string>& keys) {
  std::map<std::string, int> leaf_count;
  auto leaf = [](const std::string& k) { return k.substr(k.rfind('.') == std::string::npos ? 0 : k.rfind('.') + 1); };
  for (const auto& k : keys) ++leaf_count[leaf(k)];
  std::vector<std::string> labels;
  for (const auto& k : keys) labels.push_back(leaf_count[leaf(k)] > 1 ? k : leaf(k));
  return labels;
}

std::string run_name(const std::string& sweep_name, const std::string& id) {
  std::string name = sweep_name + "_" + id;
  std::replace(name.begin(), name.end(), '=', '-');
  std::replace(name.begin(), name.end(), ',', '_');
  return name;
}

std::vector<SweepAxis> parse_sweep_block(const YamlDocument& doc, const YAML::Node& block) {
  return BlockParser(doc).parse(block);
}

std::optional<Sweep> load_sweep_from_string(const std::string& text, const std::string& source,
                                            const std::string& default_name,
                                            const std::vector<std::string>& overrides,
                                            const SweepProgress& progress) {
  YAML::Node block;
  YamlDocument base = base_document(text, source, overrides, &block);
  if (!block.IsDefined()) return std::nullopt;

  Sweep sweep;
  sweep.source = source;
  sweep.axes = parse_sweep_block(base, block);
  std::vector<std::string> origins;  // per key, for messages
  for (const auto& axis : sweep.axes) {
    for (std::size_t k = 0; k < axis.keys.size(); ++k) {
      sweep.keys.push_back(axis.keys[k]);
      origins.push_back(axis.values[k].front().origin);
    }
  }
  for (const auto& o : overrides) {
    const std::string path = o.substr(0, o.find('='));
    if (path_covers("sweep", path)) continue;
    for (std::size_t k = 0; k < sweep.keys.size(); ++k) {
      if (path_covers(path, sweep.keys[k]) || path_covers(sweep.keys[k], path)) {
        throw ConfigError(fmt::format("--set {}: {} is swept ({}); change the sweep block instead", o, sweep.keys[k], origins[k]));
      }
    }
  }
  // The file without its sweep block must be a valid experiment: its own errors are reported
  // as such, and every error below is then one of a swept value.
  sweep.name = parse_experiment(base, default_name).name;

  std::size_t total = 1;
  for (const auto& axis : sweep.axes) {
    if (total > kMaxSweepRuns / axis.size()) {
      throw ConfigError(fmt::format("{}: sweep: more than {} runs; split the sweep", source, kMaxSweepRuns));
    }
    total *= axis.size();
  }
  const std::vector<std::string> labels = run_id_labels(sweep.keys);
  std::map<std::string, std::size_t> ids;
  // No reserve(total): a run holds its resolved config (KBs) and total may be 10^6, so memory
  // grows with the runs validated, not with the runs promised.
  std::vector<std::size_t> digit(sweep.axes.size(), 0);
  for (std::size_t index = 0; index < total; ++index) {
    // Mixed-radix digits of `index`, the last axis fastest.
    std::size_t rest = index;
    for (std::size_t a = sweep.axes.size(); a-- > 0;) {
      digit[a] = rest % sweep.axes[a].size();
      rest /= sweep.axes[a].size();
    }
    SweepRun run;
    run.index = index;
    std::vector<std::pair<std::string, const std::string*>> assignments;  // (key=value, origin)
    std::vector<std::string> applied, id_parts;
    for (std::size_t a = 0; a < sweep.axes.size(); ++a) {
      const SweepAxis& axis = sweep.axes[a];
      for (std::size_t k = 0; k < axis.keys.size(); ++k) {
        const SweepValue& v = axis.values[k][digit[a]];
        assignments.emplace_back(axis.keys[k] + "=" + v.yaml, &v.origin);
        applied.push_back(v.origin + " " + assignments.back().first);
        id_parts.push_back(labels[run.values.size()] + "=" + sanitise_id_part(v.text));
        run.values.push_back(v.text);
      }
    }
    run.id = fmt::format("{}", fmt::join(id_parts, ","));
    auto resolve = [&](YamlDocument doc) {
      for (const auto& [assignment, origin] : assignments) doc.apply_override(assignment, *origin);
      return parse_experiment(doc, default_name);
    };
    try {
      // A run starts from a copy of the base parsed above, not from the text again. The copy
      // has no file positions, so a run it fails is resolved once more from the text: the
      // error names the file:line:column a fresh read of the file gives.
      try {
        run.config = resolve(base.copy_without_positions());
      } catch (const ConfigError&) {
        run.config = resolve(base_document(text, source, overrides, nullptr));
      }
    } catch (const ConfigError& e) {
      const std::string message = e.what();
      if (message.compare(0, 6, "sweep ") == 0) throw;
      throw ConfigError(fmt::format("{} (in sweep run '{}': {})", message, run.id, fmt::join(applied, "; ")));
    }
    if (run.id.size() > kMaxIdLength) {
      throw ConfigError(fmt::format("{}: sweep: run id '{}' has {} characters, more than the {} a directory name may have "
                                    "here; sweep fewer keys or shorter values", source, run.id, run.id.size(), kMaxIdLength));
    }
    auto [it, fresh] = ids.emplace(run.id, index);
    if (!fresh) {
      throw ConfigError(fmt::format("{}: sweep: runs {} and {} both get the id '{}' (values that differ only in characters "
                                    "a directory name cannot hold); make them differ", source, it->second, index, run.id));
    }
    run.config.name = run_name(sweep.name, run.id);
    if (run.config.name.size() > kMaxNameLength) {  // its config.yaml must run as is, and names it
      throw ConfigError(fmt::format("{}: sweep: run name '{}' ({} characters: the sweep name, '_' and the run id) is longer "
                                    "than the {} a run name may have; shorten `name` or the swept values", source,
                                    run.config.name, run.config.name.size(), kMaxNameLength));
    }
    sweep.runs.push_back(std::move(run));
    if (progress && (index + 1 == total || (index + 1) % kProgressEvery == 0)) progress(index + 1, total);
  }
  return sweep;
}

std::optional<Sweep> load_sweep(const std::string& path, const std::vector<std::string>& overrides) {
  return load_sweep_from_string(read_config_text(path), path, default_config_name(path), overrides);
}

}  // namespace fdcmac
