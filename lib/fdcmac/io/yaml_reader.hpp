// Strict reading of YAML configuration (STYLE.md "Strict YAML").
//
// YamlDocument owns a parsed file plus any `key.path=value` overrides (from --set or a sweep);
// it rejects malformed YAML and duplicate keys (yaml-cpp 0.7 accepts those silently) when
// loading. MapReader reads one mapping: each typed getter validates type and range, and
// finish() rejects every key nobody asked for, with a did-you-mean suggestion. Every error is
// a ConfigError whose message is "<where>: <key.path>: expected <what>, got <value>", where
// <where> is file:line:column (1-based) or the --set text that supplied the value.
//
// A config is one YAML document without anchors or aliases: a second document (`---`) would
// be dropped by the loader, and aliases let a 1 KB file expand to 10^9 nodes (an "alias bomb")
// that every walk over the tree follows; both are refused at their file:line:column.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "fdcmac/io/config_error.hpp"

namespace fdcmac {

// Configs are a few KB; the bound stops an endless input (/dev/zero, a runaway pipe).
inline constexpr std::size_t kMaxConfigBytes = std::size_t{16} << 20;

// The whole text of the config `path`, read exactly once: "-" is standard input, and pipes,
// FIFOs, process substitution (<(...)) and /dev/stdin work. Throws ConfigError
// "<path>: cannot open config file: <errno text>" (or "cannot read", for a read error such as
// /proc/self/mem's EIO, a directory, or more than kMaxConfigBytes).
std::string read_config_text(const std::string& path);

// The experiment name of a config without a `name:` key: the file's stem; "stdin" for "-" and
// /dev/stdin; "pipe" for a descriptor path such as process substitution's /dev/fd/63.
std::string default_config_name(const std::string& path);

class YamlDocument {
 public:
  // Throws ConfigError for a missing/unreadable file, malformed YAML or a duplicate key.
  static YamlDocument from_file(const std::string& path);
  static YamlDocument from_string(const std::string& text, const std::string& source_name);

  // Applies "a.b.c=value": value is parsed as YAML (so 1.5, true, [0, 1.2] work); missing
  // intermediate maps are created. `origin` describes where it came from (e.g. "--set").
  void apply_override(const std::string& assignment, const std::string& origin = "--set");

  const YAML::Node& root() const { return root_; }

  // A deep copy (YAML::Clone), overrides and all, whose nodes carry no file positions: where()
  // cannot locate them. For work that succeeds without messages, e.g. each run of a sweep,
  // which re-reads the text to report an error at its file:line:column.
  YamlDocument copy_without_positions() const;

  // Takes the top-level key `key` out of the document and returns its value (undefined when
  // absent), marks intact; e.g. the `sweep:` block, which parse_experiment does not accept.
  YAML::Node remove_top_level(const std::string& key);
  const std::string& source_name() const { return source_; }

  // Where the node at key path `path` came from: "--set a.b=v" or "file:line:col".
  std::string where(const std::string& path, const YAML::Node& node) const;

  // The key path of the latest override (--set or sweep value) at, inside or above `path`
  // ("" when the file gave everything there): the value that last changed that part.
  std::string latest_override(const std::string& path) const;

 private:
  YamlDocument(YAML::Node root, std::string source) : root_(std::move(root)), source_(std::move(source)) {}
  YAML::Node root_;
  std::string source_;
  std::vector<std::pair<std::string, std::string>> overrides_;  // (key path, origin text)
};

// Every angle a config gives (rad: phases, start angles, orientations, joint positions and
// amplitudes) has |value| <= this (docs/reliability.md "Limits"): with ω t added, a phase of that
// size keeps the sum to ulp(1e6) = 1.2e-10 rad; at 1e300 the sum is the phase alone, and q_d is
// constant while q̇_d is not. Refused at the key (NumberRange::angle()).
inline constexpr double kMaxAngleMagnitude = 1e6;

// Closed/open interval check for numbers; the text goes into error messages.
struct NumberRange {
  double lo = -1e308;
  double hi = 1e308;
  bool lo_open = false;
  bool hi_open = false;
  static NumberRange any() { return {}; }
  static NumberRange positive() { return {0.0, 1e308, true, false}; }
  static NumberRange non_negative() { return {0.0, 1e308, false, false}; }
  static NumberRange closed(double lo, double hi) { return {lo, hi, false, false}; }
  // [−kMaxAngleMagnitude, kMaxAngleMagnitude]: the one range of every angle of a config.
  static NumberRange angle() { return closed(-kMaxAngleMagnitude, kMaxAngleMagnitude); }
  bool contains(double v) const;
  std::string describe() const;
};

class MapReader {
 public:
  // `node` may be null/undefined (the whole block omitted): every getter then returns its default.
  MapReader(const YamlDocument& doc, const YAML::Node& node, std::string path);

  bool has(const std::string& key);
  double number(const std::string& key, double fallback, const NumberRange& range = NumberRange::any());
  long long integer(const std::string& key, long long fallback, long long lo, long long hi);
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback);
  std::string choice(const std::string& key, const std::string& fallback, const std::vector<std::string>& allowed);
  // A fixed-length list of numbers (e.g. a 2-vector), each in `range`.
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback,
                              std::size_t length, const NumberRange& range = NumberRange::any());
  // One number for all `length` entries, or a list of `length` numbers, each in `range`;
  // `one_means` says what a single number stands for ("both joints", "for all five columns").
  std::vector<double> numbers_or_one(const std::string& key, const std::vector<double>& fallback, std::size_t length,
                                     const NumberRange& range, const std::string& one_means);
  // A list of integers of any length >= 1, each in [lo, hi].
  std::vector<long long> integers(const std::string& key, const std::vector<long long>& fallback, long long lo, long long hi);
  // A list of at least `min_rows` lists of `row_length` numbers each (e.g. points [[x, y], …]);
  // an error names the entry, key[i] or key[i][j].
  std::vector<std::vector<double>> number_rows(const std::string& key, const std::vector<std::vector<double>>& fallback,
                                               std::size_t row_length, std::size_t min_rows,
                                               const NumberRange& range = NumberRange::any());
  // A list of mappings (e.g. a schedule), each read as key[i]; empty when absent.
  std::vector<MapReader> maps(const std::string& key);
  // The file the document was read from ("--set" text for a value given on the command line).
  const std::string& source_name() const;
  // The raw node (for values with several accepted shapes); marks the key as known.
  YAML::Node raw(const std::string& key);
  MapReader child(const std::string& key);

  // Throws for the first key present in the map that no getter asked for.
  void finish() const;

  // Error helpers, for validation that spans several keys.
  [[noreturn]] void fail(const std::string& key, const std::string& message) const;
  std::string key_path(const std::string& key) const { return path_.empty() ? key : path_ + "." + key; }
  std::string where(const std::string& key) const;
  // The key, relative to this map (e.g. "placement.start"), of the latest --set or sweep value
  // given inside it; "" when none was, or when one gave the whole map (fail() on any key of it
  // then names that value already). For an error about several keys together: fail() on it
  // names the command-line value that last changed them, not a line of the file.
  std::string latest_override() const;

 private:
  const YAML::Node* find(const std::string& key);  // marks as known; null if absent
  [[noreturn]] void type_error(const std::string& key, const YAML::Node& value, const std::string& expected) const;

  const YamlDocument* doc_;
  YAML::Node node_;
  std::string path_;
  std::vector<std::pair<std::string, std::pair<YAML::Node, YAML::Node>>> entries_;  // key -> (key node, value node)
  std::vector<std::string> known_;
};

// The components of a key path, "a.b.c" → {a, b, c}; an empty one (a leading, trailing or double dot) is kept.
std::vector<std::string> split_key_path(const std::string& path);

// Levenshtein distance, for did-you-mean suggestions.
std::size_t edit_distance(const std::string& a, const std::string& b);
// "; did you mean 'x'?" or "" when nothing is close.
std::string did_you_mean(const std::string& key, const std::vector<std::string>& candidates);

}  // namespace fdcmac
