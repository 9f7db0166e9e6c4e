#include "fdcmac/io/yaml_reader.hpp"

#include "fdcmac/io/file_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/parser.h>

namespace fdcmac {
namespace {

std::string mark_text(const std::string& source, const YAML::Mark& mark) {
  if (mark.is_null()) return source;
  return fmt::format("{}:{}:{}", source, mark.line + 1, mark.column + 1);
}

std::string scalar_text(const YAML::Node& value) {
  if (value.IsScalar()) return fmt::format("'{}'", value.Scalar());
  if (value.IsSequence()) return value.size() == 0 ? std::string("an empty list") : fmt::format("a list of {}", value.size());
  if (value.IsMap()) return "a mapping";
  return "nothing";
}

// yaml-cpp 0.7 keeps the first of two equal keys and drops the second without a word.
void check_duplicate_keys(const YAML::Node& node, const std::string& source, const std::string& path) {
  if (node.IsMap()) {
    std::map<std::string, YAML::Mark> seen;
    for (const auto& kv : node) {
      const std::string key = kv.first.IsScalar() ? kv.first.Scalar() : std::string("<complex key>");
      const std::string full = path.empty() ? key : path + "." + key;
      auto [it, inserted] = seen.emplace(key, kv.first.Mark());
      if (!inserted) {
        throw ConfigError(fmt::format("{}: {}: duplicate key (first given at line {})",
                                      mark_text(source, kv.first.Mark()), full, it->second.line + 1));
      }
      check_duplicate_keys(kv.second, source, full);
    }
  } else if (node.IsSequence()) {
    for (std::size_t i = 0; i < node.size(); ++i) {
      check_duplicate_keys(node[i], source, fmt::format("{}[{}]", path, i));
    }
  }
}

// Walks the parser's events (before any tree is built) and refuses what a config must not hold:
// an anchor or alias, whose expansion is unbounded, and a second document.
class StructureCheck : public YAML::EventHandler {
 public:
  explicit StructureCheck(const std::string& source) : source_(source) {}
  void OnDocumentStart(const YAML::Mark& mark) override {
    if (++documents_ > 1) {
      throw ConfigError(fmt::format("{}: a second YAML document ('---') is not accepted: a config is one document",
                                    mark_text(source_, mark)));
    }
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { refuse(mark, "an alias (*name)"); }
  void OnAnchor(const YAML::Mark& mark, const std::string& name) override {
    refuse(mark, fmt::format("an anchor (&{})", name));
  }
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

 private:
  [[noreturn]] void refuse(const YAML::Mark& mark, const std::string& what) const {
    throw ConfigError(fmt::format("{}: {} is not accepted in a config: anchors and aliases can expand without bound; "
                                  "write the value out", mark_text(source_, mark), what));
  }
  const std::string& source_;
  int documents_ = 0;
};

YAML::Node parse(const std::string& text, const std::string& source) {
  try {
    // An anchor needs '&', an alias '*', a second document "---" or "...": without them (most
    // configs, and every sweep run's re-read of one) the event pass cannot find anything.
    if (text.find_first_of("&*") != std::string::npos || text.find("---") != std::string::npos ||
        text.find("...") != std::string::npos) {
      std::istringstream in(text);
      YAML::Parser parser(in);
      StructureCheck check(source);
      while (parser.HandleNextDocument(check)) {
      }
    }
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}: malformed YAML: {}", mark_text(source, e.mark), e.msg));
  }
}

bool is_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char ch) { return std::isdigit(ch) != 0; });
}


}  // namespace

std::string read_config_text(const std::string& path) {
  try {
    return read_file(path, "config file", kMaxConfigBytes);
  } catch (const FileReadError& e) {
    throw ConfigError(e.what());
  }
}

std::string default_config_name(const std::string& path) {
  namespace fs = std::filesystem;
  if (path == "-" || path == "/dev/stdin") return "stdin";
  // /dev/fd/N, /proc/self/fd/N, /proc/<pid>/fd/N: a descriptor, usually <(...); its stem is N.
  const fs::path p(path);
  if (is_digits(p.filename().string()) && p.parent_path().filename() == "fd") {
    return p.filename() == "0" ? "stdin" : "pipe";
  }
  return p.stem().string();
}

YamlDocument YamlDocument::from_file(const std::string& path) { return from_string(read_config_text(path), path); }

YamlDocument YamlDocument::from_string(const std::string& text, const std::string& source_name) {
  YAML::Node root = parse(text, source_name);
  if (root.IsNull()) root = YAML::Node(YAML::NodeType::Map);  // an empty file means all defaults
  if (!root.IsMap()) {
    throw ConfigError(fmt::format("{}: expected a mapping of keys at the top level, got {}",
                                  mark_text(source_name, root.Mark()), scalar_text(root)));
  }
  check_duplicate_keys(root, source_name, "");
  return YamlDocument(root, source_name);
}

void YamlDocument::apply_override(const std::string& assignment, const std::string& origin) {
  const std::string shown = fmt::format("{} {}", origin, assignment);
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw ConfigError(fmt::format("{}: expected key.path=value", shown));
  }
  const std::string path = assignment.substr(0, eq);
  const std::vector<std::string> parts = split_key_path(path);
  for (const std::string& part : parts) {
    if (part.empty()) throw ConfigError(fmt::format("{}: empty component in key path '{}'", shown, path));
  }
  YAML::Node value = parse(assignment.substr(eq + 1), shown);
  check_duplicate_keys(value, shown, path);

  YAML::Node cursor;
  cursor.reset(root_);  // reset() rebinds; operator= would overwrite the referenced node
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    YAML::Node next = cursor[parts[i]];
    if (!next.IsDefined() || next.IsNull()) {
      cursor[parts[i]] = YAML::Node(YAML::NodeType::Map);
      next.reset(cursor[parts[i]]);
    } else if (!next.IsMap()) {
      const std::string prefix = fmt::format("{}", fmt::join(parts.begin(), parts.begin() + static_cast<long>(i) + 1, "."));
      throw ConfigError(fmt::format("{}: {} is not a mapping, so it has no key '{}'", shown, prefix, parts[i + 1]));
    }
    cursor.reset(next);
  }
  cursor[parts.back()] = value;
  overrides_.emplace_back(path, shown);
}

YamlDocument YamlDocument::copy_without_positions() const {
  YamlDocument copy(YAML::Clone(root_), source_);
  copy.overrides_ = overrides_;
  return copy;
}

YAML::Node YamlDocument::remove_top_level(const std::string& key) {
  const YAML::Node& croot = root_;  // const lookup: never inserts a key
  YAML::Node value(YAML::NodeType::Undefined);  // a default Node would be a defined null
  if (!croot[key].IsDefined()) return value;
  value.reset(croot[key]);
  root_.remove(key);
  return value;
}

std::string YamlDocument::where(const std::string& path, const YAML::Node& node) const {
  // The latest override whose path equals `path` or is a prefix of it supplied the value; one
  // inside `path` created it (`--set contrl.gain=1` makes the unknown section `contrl`).
  auto inside = [](const std::string& outer, const std::string& inner) {
    return inner.size() > outer.size() && inner.compare(0, outer.size(), outer) == 0 &&
           (inner[outer.size()] == '.' || inner[outer.size()] == '[');
  };
  for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
    const std::string& p = it->first;
    if (path == p || inside(p, path)) return it->second;
  }
  for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
    if (inside(path, it->first) && (!node.IsDefined() || node.Mark().is_null())) return it->second;
  }
  return mark_text(source_, node.IsDefined() ? node.Mark() : YAML::Mark::null_mark());
}

std::string YamlDocument::latest_override(const std::string& path) const {
  auto at_or_inside = [](const std::string& outer, const std::string& inner) {
    return inner.compare(0, outer.size(), outer) == 0 &&
           (inner.size() == outer.size() || inner[outer.size()] == '.' || inner[outer.size()] == '[');
  };
  for (auto it = overrides_.rbegin(); it != overrides_.rend(); ++it) {
    if (path.empty() || at_or_inside(path, it->first) || at_or_inside(it->first, path)) return it->first;
  }
  return "";
}

bool NumberRange::contains(double v) const {
  if (!std::isfinite(v)) return false;
  if (lo_open ? !(v > lo) : !(v >= lo)) return false;
  if (hi_open ? !(v < hi) : !(v <= hi)) return false;
  return true;
}

std::string NumberRange::describe() const {
  const bool has_lo = lo > -1e307;
  const bool has_hi = hi < 1e307;
  if (has_lo && has_hi) return fmt::format("a number in {}{}, {}{}", lo_open ? "(" : "[", lo, hi, hi_open ? ")" : "]");
  if (has_lo) return fmt::format("a number {} {}", lo_open ? ">" : ">=", lo);
  if (has_hi) return fmt::format("a number {} {}", hi_open ? "<" : "<=", hi);
  return "a finite number";
}

MapReader::MapReader(const YamlDocument& doc, const YAML::Node& node, std::string path)
    : doc_(&doc), path_(std::move(path)) {
  if (!node.IsDefined() || node.IsNull()) return;
  node_.reset(node);
  if (!node.IsMap()) {
    throw ConfigError(fmt::format("{}: {}: expected a mapping of keys, got {}", doc.where(path_, node),
                                  path_.empty() ? "<top level>" : path_, scalar_text(node)));
  }
  for (const auto& kv : node) {
    YAML::Node k, v;
    k.reset(kv.first);
    v.reset(kv.second);
    entries_.push_back({k.IsScalar() ? k.Scalar() : std::string("<complex key>"), {k, v}});
  }
}

const YAML::Node* MapReader::find(const std::string& key) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.push_back(key);
  for (const auto& e : entries_) {
    if (e.first == key) return &e.second.second;
  }
  return nullptr;
}

std::string MapReader::where(const std::string& key) const {
  for (const auto& e : entries_) {
    if (e.first == key) return doc_->where(key_path(key), e.second.second);
  }
  return doc_->where(key_path(key), node_);
}

std::string MapReader::latest_override() const {
  const std::string p = doc_->latest_override(path_);
  if (p.size() <= path_.size()) return "";
  return path_.empty() ? p : p.substr(path_.size() + (p[path_.size()] == '.' ? 1 : 0));
}

void MapReader::fail(const std::string& key, const std::string& message) const {
  throw ConfigError(fmt::format("{}: {}: {}", where(key), key_path(key), message));
}

void MapReader::type_error(const std::string& key, const YAML::Node& value, const std::string& expected) const {
  fail(key, fmt::format("expected {}, got {}", expected, scalar_text(value)));
}

bool MapReader::has(const std::string& key) {
  const YAML::Node* v = find(key);
  return v != nullptr && !v->IsNull();
}

double MapReader::number(const std::string& key, double fallback, const NumberRange& range) {
  const YAML::Node* v = find(key);
  if (v == nullptr) return fallback;
  double out = 0.0;
  if (!v->IsScalar() || !YAML::convert<double>::decode(*v, out) || !range.contains(out)) {
    type_error(key, *v, range.describe());
  }
  return out;
}

long long MapReader::integer(const std::string& key, long long fallback, long long lo, long long hi) {
  const YAML::Node* v = find(key);
  if (v == nullptr) return fallback;
  long long out = 0;
  const std::string expected = fmt::format("a whole number in [{}, {}]", lo, hi);
  if (!v->IsScalar() || !YAML::convert<long long>::decode(*v, out) || out < lo || out > hi) {
    type_error(key, *v, expected);
  }
  return out;
}

bool MapReader::boolean(const std::string& key, bool fallback) {
  const YAML::Node* v = find(key);
  if (v == nullptr) return fallback;
  bool out = false;
  if (!v->IsScalar() || !YAML::convert<bool>::decode(*v, out)) type_error(key, *v, "true or false");
  return out;
}

std::string MapReader::text(const std::string& key, const std::string& fallback) {
  const YAML::Node* v = find(key);
  if (v == nullptr) return fallback;
  if (!v->IsScalar()) type_error(key, *v, "a string");
  return v->Scalar();
}

std::string MapReader::choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed) {
  const std::string value = text(key, fallback);
  if (std::find(allowed.begin(), allowed.end(), value) == allowed.end()) {
    fail(key, fmt::format("expected one of {}, got '{}'{}", fmt::join(allowed, ", "), value, did_you_mean(value, allowed)));
  }
  return value;
}

std::vector<double> MapReader::numbers(const std::string& key, const std::vector<double>& fallback,
                                       std::size_t length, const NumberRange& range) {
  const YAML::Node* v = find(key);
  if (v == nullptr) return fallback;
  const std::string expected = fmt::format("a list of {} numbers, each {}", length, range.describe());
  if (!v->IsSequence() || v->size() != length) type_error(key, *v, expected);
  std::vector<double> out(length);
  for (std::size_t i = 0; i < length; ++i) {
    const YAML::Node item = (*v)[i];
    if (!item.IsScalar() || !YAML::convert<double>::decode(item, out[i]) || !range.contains(out[i])) {
      throw ConfigError(fmt::format("{}: {}[{}]: expected {}, got {}", doc_->where(key_path(key), item),
                                    key_path(key), i, range.describe(), scalar_text(item)));
    }
  }
  return out;
}

std::vector<double> MapReader::numbers_or_one(const std::string& key, const std::vector<double>& fallback,
                                              std::size_t length, const NumberRange& range,
                                              const std::string& one_means) {
  const YAML::Node* v = find(key);
  if (v == nullptr) return fallback;
  const std::string expected = fmt::format("{} ({}) or a list of {} such numbers", range.describe(), one_means, length);
  if (v->IsSequence() && v->size() == length) return numbers(key, fallback, length, range);  // per-entry errors
  double out = 0.0;
  if (!v->IsScalar() || !YAML::convert<double>::decode(*v, out) || !range.contains(out)) type_error(key, *v, expected);
  return std::vector<double>(length, out);
}

std::vector<std::vector<double>> MapReader::number_rows(const std::string& key, const std::vector<std::vector<double>>& fallback,
                                                        std::size_t row_length, std::size_t min_rows, const NumberRange& range) {
  const YAML::Node* v = find(key);
  if (v == nullptr) return fallback;
  const std::string each = fmt::format("a list of {} numbers, each {}", row_length, range.describe());
  if (!v->IsSequence() || v->size() < min_rows) type_error(key, *v, fmt::format("a list of at least {} entries, each {}", min_rows, each));
  std::vector<std::vector<double>> out(v->size(), std::vector<double>(row_length));
  for (std::size_t i = 0; i < v->size(); ++i) {
    const YAML::Node row = (*v)[i];
    if (!row.IsSequence() || row.size() != row_length) {
      throw ConfigError(fmt::format("{}: {}[{}]: expected {}, got {}", doc_->where(key_path(key), row), key_path(key), i, each,
                                    scalar_text(row)));
    }
    for (std::size_t j = 0; j < row_length; ++j) {
      const YAML::Node item = row[j];
      if (!item.IsScalar() || !YAML::convert<double>::decode(item, out[i][j]) || !range.contains(out[i][j])) {
        throw ConfigError(fmt::format("{}: {}[{}][{}]: expected {}, got {}", doc_->where(key_path(key), item), key_path(key), i,
                                      j, range.describe(), scalar_text(item)));
      }
    }
  }
  return out;
}

std::vector<MapReader> MapReader::maps(const std::string& key) {
  const YAML::Node* v = find(key);
  std::vector<MapReader> out;
  if (v == nullptr || v->IsNull()) return out;
  if (!v->IsSequence()) type_error(key, *v, "a list of mappings");
  for (std::size_t i = 0; i < v->size(); ++i) out.emplace_back(*doc_, (*v)[i], fmt::format("{}[{}]", key_path(key), i));
  return out;
}

const std::string& MapReader::source_name() const { return doc_->source_name(); }

std::vector<long long> MapReader::integers(const std::string& key, const std::vector<long long>& fallback, long long lo, long long hi) {
  const YAML::Node* v = find(key);
  if (v == nullptr) return fallback;
  const std::string each = fmt::format("a whole number in [{}, {}]", lo, hi);
  if (!v->IsSequence() || v->size() == 0) type_error(key, *v, "a non-empty list, each " + each);
  std::vector<long long> out(v->size());
  for (std::size_t i = 0; i < v->size(); ++i) {
    const YAML::Node item = (*v)[i];
    if (!item.IsScalar() || !YAML::convert<long long>::decode(item, out[i]) || out[i] < lo || out[i] > hi) {
      throw ConfigError(fmt::format("{}: {}[{}]: expected {}, got {}", doc_->where(key_path(key), item),
                                    key_path(key), i, each, scalar_text(item)));
    }
  }
  return out;
}

YAML::Node MapReader::raw(const std::string& key) {
  const YAML::Node* v = find(key);
  return v == nullptr ? YAML::Node() : *v;
}

MapReader MapReader::child(const std::string& key) {
  const YAML::Node* v = find(key);
  return MapReader(*doc_, v == nullptr ? YAML::Node() : *v, key_path(key));
}

void MapReader::finish() const {
  for (const auto& e : entries_) {
    if (std::find(known_.begin(), known_.end(), e.first) != known_.end()) continue;
    throw ConfigError(fmt::format("{}: {}: unknown key{}{}", doc_->where(key_path(e.first), e.second.first),
                                  key_path(e.first), did_you_mean(e.first, known_),
                                  known_.empty() ? "" : fmt::format(" (known keys here: {})", fmt::join(known_, ", "))));
  }
}

std::vector<std::string> split_key_path(const std::string& path) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const auto dot = path.find('.', start);
    parts.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return parts;
    start = dot + 1;
  }
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
    }
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

// Whether the letters of `short_text` appear in `long_text` in order (a key with letters left out).
bool is_subsequence(const std::string& short_text, const std::string& long_text) {
  std::size_t i = 0;
  for (char ch : long_text) {
    if (i < short_text.size() && short_text[i] == ch) ++i;
  }
  return i == short_text.size();
}

std::string did_you_mean(const std::string& key, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_d = 0;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(key, c);
    if (best.empty() || d < best_d) {
      best = c;
      best_d = d;
    }
  }
  const std::size_t limit = std::max<std::size_t>(2, key.size() / 3);
  if (!best.empty() && best_d <= limit) return fmt::format("; did you mean '{}'?", best);
  // Letters left out ("contrl" for "controller"): the one unique candidate that contains the
  // key's letters in order, when the key keeps its first letter and at least half of them.
  std::string only;
  for (const auto& c : candidates) {
    if (key.size() >= 3 && key.size() * 2 >= c.size() && c[0] == key[0] && is_subsequence(key, c)) {
      if (!only.empty()) return "";
      only = c;
    }
  }
  if (only.empty()) return "";
  return fmt::format("; did you mean '{}'?", only);
}

}  // namespace fdcmac
