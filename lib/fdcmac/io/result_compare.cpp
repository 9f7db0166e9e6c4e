#include "fdcmac/io/result_compare.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>

#include <fmt/format.h>
#include <fnmatch.h>

#include "fdcmac/io/config_error.hpp"
#include "fdcmac/io/file_reader.hpp"
#include "fdcmac/io/json.hpp"

namespace fdcmac {
namespace {

namespace fs = std::filesystem;
using Kind = Difference::Kind;

constexpr double kInf = std::numeric_limits<double>::infinity();


bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

bool matches_glob(const std::string& pattern, const std::string& relative) {
  if (pattern.find('/') != std::string::npos) return ::fnmatch(pattern.c_str(), relative.c_str(), 0) == 0;
  std::size_t start = 0;
  while (start <= relative.size()) {
    const auto slash = relative.find('/', start);
    const std::string part = relative.substr(start, slash == std::string::npos ? std::string::npos : slash - start);
    if (::fnmatch(pattern.c_str(), part.c_str(), 0) == 0) return true;
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return false;
}

bool ignored(const CompareOptions& options, const std::string& relative) {
  return std::any_of(options.ignore.begin(), options.ignore.end(),
                     [&](const std::string& p) { return matches_glob(p, relative); });
}

// provenance.json, provenance-shard-K-of-N.json (experiment/provenance.hpp): build, machine and
// times, the one file that differs between identical runs — never compared.
bool is_provenance(const std::string& relative) {
  const std::string name = fs::path(relative).filename().string();
  return ::fnmatch("provenance*.json", name.c_str(), 0) == 0;
}

// By extension, case-sensitive: .csv .json .yaml .yml.
FileKind file_kind(const std::string& path) {
  if (ends_with(path, ".csv")) return FileKind::csv;
  if (ends_with(path, ".json")) return FileKind::json;
  if (ends_with(path, ".yaml") || ends_with(path, ".yml")) return FileKind::yaml;
  return FileKind::other;
}

void add_files(const fs::path& root, const fs::path& dir, const char* side, std::vector<std::string>& out) {
  std::error_code ec;
  auto fail = [&](const fs::path& where) {
    throw ConfigError(fmt::format("compare: cannot read {} directory {}: {}", side, where.string(), ec.message()));
  };
  fs::directory_iterator it(dir, ec);
  if (ec) fail(dir);
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) fail(dir);
    const fs::path path = it->path();
    // A symbolic link to a file counts as the file; one to a directory is not followed (no
    // cycles), and a dangling one is skipped.
    const fs::file_status link = fs::symlink_status(path, ec);
    if (ec) fail(path);
    const fs::file_status status = fs::status(path, ec);
    if (ec && status.type() != fs::file_type::not_found) fail(path);
    ec.clear();
    if (fs::is_directory(link)) add_files(root, path, side, out);
    if (fs::is_regular_file(status)) out.push_back(path.lexically_relative(root).generic_string());
  }
  if (ec) fail(dir);
}

// The regular files under `root`, as sorted '/'-separated relative paths. Throws ConfigError
// naming the directory that cannot be listed (`side`: EXPECTED or ACTUAL).
std::vector<std::string> list_files(const fs::path& root, const char* side) {
  std::vector<std::string> out;
  add_files(root, root, side, out);
  std::sort(out.begin(), out.end());
  return out;
}

// Accumulates the comparisons of one file.
class FileComparer {
 public:
  FileComparer(FileResult& result, const CompareOptions& options) : r_(result), o_(options) {}

  void add(Kind kind, std::string column, std::size_t row, std::string expected, std::string actual,
           std::string detail = {}) {
    Difference d;
    d.kind = kind;
    d.file = r_.file;
    d.column = std::move(column);
    d.row = row;
    d.expected = std::move(expected);
    d.actual = std::move(actual);
    d.detail = std::move(detail);
    if (kind == Kind::text) d.deviation = kInf;
    // A column or key only in ACTUAL is a schema change: accepted and listed unless strict.
    const bool added = kind == Kind::extra_column || kind == Kind::extra_key;
    (added && !o_.strict ? r_.added : r_.differences).push_back(std::move(d));
  }

  // A cell or value: numbers with the tolerance, everything else as text.
  void value(const std::string& column, std::size_t row, const std::string& e_text, const std::string& a_text,
             bool numbers_allowed = true) {
    ++r_.values;
    if (e_text == a_text) return;
    ++r_.not_identical;
    double e = 0, a = 0;
    if (!numbers_allowed || !parse_number(e_text, e) || !parse_number(a_text, a)) {
      add(Kind::text, column, row, e_text, a_text);
      return;
    }
    if (e == a || (std::isnan(e) && std::isnan(a))) return;  // e.g. "1e-07" and "1E-7"
    Difference d;
    d.kind = Kind::value;
    d.file = r_.file;
    d.column = column;
    d.row = row;
    d.expected = e_text;
    d.actual = a_text;
    d.tolerance = o_.atol + o_.rtol * std::fabs(e);
    const bool finite = std::isfinite(e) && std::isfinite(a);
    d.deviation = finite ? std::fabs(a - e) : kInf;  // NaN or inf against a number
    if (finite) {
      r_.max_abs_diff = std::max(r_.max_abs_diff, d.deviation);
      if (e != 0.0) r_.max_rel_diff = std::max(r_.max_rel_diff, d.deviation / std::fabs(e));
    }
    if (!r_.has_closest || d.excess() > r_.closest.excess()) {
      r_.closest = d;
      r_.has_closest = true;
    }
    // Not finite and not equal (inf against a number, NaN against a number) always differs,
    // though the tolerance of an infinite expected value is infinite too.
    if (!finite || !(d.deviation <= d.tolerance)) r_.differences.push_back(std::move(d));
  }

 private:
  FileResult& r_;
  const CompareOptions& o_;
};

void unreadable(FileComparer& c, const std::string& side, const std::string& why) {
  c.add(Kind::unreadable, "", 0, "", "", fmt::format("{}: {}", side, why));
}

// Runs `read` (reading or parsing one side); an exception is an unreadable difference of that side.
template <class Read>
bool readable(FileComparer& c, const char* side, Read&& read) {
  try {
    read();
    return true;
  } catch (const std::exception& ex) {
    unreadable(c, side, ex.what());
    return false;
  }
}

void compare_csv(const std::string& e_text, const std::string& a_text, FileComparer& c) {
  CsvRows e, a;
  if (!readable(c, "EXPECTED", [&] { e = parse_csv_rows(e_text); })) return;
  if (!readable(c, "ACTUAL", [&] { a = parse_csv_rows(a_text); })) return;
  const auto& eh = e.header;
  const auto& ah = a.header;
  std::map<std::string, std::size_t> a_index;
  for (std::size_t i = 0; i < ah.size(); ++i) a_index.emplace(ah[i], i);
  const std::set<std::string> e_names(eh.begin(), eh.end());
  std::vector<std::pair<std::size_t, std::size_t>> common;  // column in e, in a
  for (std::size_t i = 0; i < eh.size(); ++i) {
    const auto it = a_index.find(eh[i]);
    if (it == a_index.end()) {
      c.add(Kind::missing_column, eh[i], 0, "", "");
    } else {
      common.emplace_back(i, it->second);
    }
  }
  for (const auto& name : ah) {
    if (e_names.count(name) == 0) c.add(Kind::extra_column, name, 0, "", "");
  }
  // Added columns may sit anywhere; the columns both have must keep their order.
  const bool reordered = !std::is_sorted(common.begin(), common.end(), [](const auto& x, const auto& y) { return x.second < y.second; });
  if (common.size() == eh.size() && reordered) {
    c.add(Kind::column_order, "", 0, fmt::format("{}", fmt::join(eh, ",")), fmt::format("{}", fmt::join(ah, ",")));
  }
  if (e.rows.size() != a.rows.size()) c.add(Kind::row_count, "", 0, fmt::format("{}", e.rows.size()), fmt::format("{}", a.rows.size()));
  // The rows both have, so a run cut short still shows where it departed.
  const std::size_t rows = std::min(e.rows.size(), a.rows.size());
  for (std::size_t r = 0; r < rows; ++r) {
    for (const auto& [ei, ai] : common) c.value(eh[ei], r + 1, e.rows[r][ei], a.rows[r][ai]);
  }
}

const char* json_kind(const Json& n) {
  switch (n.type()) {
    case Json::value_t::object: return "an object";
    case Json::value_t::array: return "an array";
    case Json::value_t::null: return "null";
    case Json::value_t::boolean: return "a boolean";
    case Json::value_t::string: return "a string";
    case Json::value_t::number_integer:
    case Json::value_t::number_unsigned:
    case Json::value_t::number_float: return "a number";
    default: return "nothing";
  }
}

std::string join_key(const std::string& path, const std::string& key) { return path.empty() ? key : path + "." + key; }

// The one field that differs between identical runs (docs/outputs.md).
constexpr const char* kWallTimeKey = "wall_time_s";

void compare_json(const Json& e, const Json& a, const std::string& path, FileComparer& c) {
  const std::string ek = json_kind(e), ak = json_kind(a);
  if (ek != ak) {
    c.add(Kind::type, path, 0, json_value_text(e), json_value_text(a), fmt::format("expected {}, actual {}", ek, ak));
    return;
  }
  if (e.is_object()) {
    for (auto it = e.begin(); it != e.end(); ++it) {
      const std::string& key = it.key();
      if (key == kWallTimeKey) continue;
      const auto av = a.find(key);
      if (av == a.end()) {
        c.add(Kind::missing_key, join_key(path, key), 0, json_value_text(it.value()), "");
        continue;
      }
      compare_json(it.value(), *av, join_key(path, key), c);
    }
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (!e.contains(it.key()) && it.key() != kWallTimeKey) c.add(Kind::extra_key, join_key(path, it.key()), 0, "", json_value_text(it.value()));
    }
    return;
  }
  if (e.is_array()) {
    if (e.size() != a.size()) {
      c.add(Kind::type, path, 0, json_value_text(e), json_value_text(a), fmt::format("expected {} elements, actual {}", e.size(), a.size()));
    }
    for (std::size_t i = 0; i < std::min(e.size(), a.size()); ++i) {
      compare_json(e[i], a[i], fmt::format("{}[{}]", path, i), c);
    }
    return;
  }
  if (e.is_null()) return;
  // Strings exactly (a quoted "123" is text, never a number); numbers with the tolerance.
  if (e.is_string()) return c.value(path, 0, e.get<std::string>(), a.get<std::string>(), false);
  c.value(path, 0, json_value_text(e), json_value_text(a), e.is_number());
}

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start < text.size()) {
    auto nl = text.find('\n', start);
    if (nl == std::string::npos) nl = text.size();
    out.push_back(text.substr(start, nl - start));
    start = nl + 1;
  }
  return out;
}

void compare_yaml(const std::string& file, const std::string& e_text, const std::string& a_text, FileComparer& c) {
  const auto e = split_lines(e_text), a = split_lines(a_text);
  // sweep-plan.yaml's `source:` is the config path as typed on the command line (relative or
  // absolute): it says where the sweep was started from, not what it computed.
  const bool plan = file == "sweep-plan.yaml" || ends_with(file, "/sweep-plan.yaml");
  if (e.size() != a.size()) c.add(Kind::line_count, "", 0, fmt::format("{}", e.size()), fmt::format("{}", a.size()));
  for (std::size_t i = 0; i < std::min(e.size(), a.size()); ++i) {
    if (plan && e[i].rfind("source: ", 0) == 0 && a[i].rfind("source: ", 0) == 0) continue;
    c.value("", i + 1, e[i], a[i], false);
  }
}

void compare_file(const fs::path& e_path, const fs::path& a_path, FileResult& result, const CompareOptions& options) {
  FileComparer c(result, options);
  std::string e_text, a_text;
  if (!fs::is_regular_file(a_path)) {
    c.add(Kind::missing_file, "", 0, "", "");
    return;
  }
  if (!readable(c, "EXPECTED", [&] { e_text = read_file(e_path.string()); })) return;
  if (!readable(c, "ACTUAL", [&] { a_text = read_file(a_path.string()); })) return;
  switch (result.kind) {
    case FileKind::csv:
      compare_csv(e_text, a_text, c);
      break;
    case FileKind::json: {
      Json e, a;
      if (!readable(c, "EXPECTED", [&] { e = parse_json(e_text, e_path.string()); })) return;
      if (!readable(c, "ACTUAL", [&] { a = parse_json(a_text, a_path.string()); })) return;
      compare_json(e, a, "", c);
      break;
    }
    case FileKind::yaml:
      compare_yaml(result.file, e_text, a_text, c);
      break;
    case FileKind::other:
      break;
  }
  // Worst first: structural, then by excess; stable, so ties stay in file order.
  std::stable_sort(result.differences.begin(), result.differences.end(), [](const Difference& x, const Difference& y) {
    if (x.structural() != y.structural()) return x.structural();
    if (x.structural()) return false;
    return x.excess() > y.excess() || (x.excess() == y.excess() && x.deviation > y.deviation);
  });
}

std::string quoted(const std::string& text) { return fmt::format("\"{}\"", text); }

// "a, b, c and 4 more"
std::string some(const std::vector<std::string>& names, std::size_t shown) {
  std::vector<std::string> first(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(std::min(shown, names.size())));
  std::string text = fmt::format("{}", fmt::join(first, ", "));
  if (names.size() > first.size()) text += fmt::format("{}and {} more", first.empty() ? "" : " ", names.size() - first.size());
  return text;
}

}  // namespace

double Difference::excess() const {
  if (kind == Kind::text || std::isinf(deviation)) return kInf;
  if (tolerance > 0) return deviation / tolerance;
  return deviation > 0 ? kInf : 0.0;
}

std::string describe(const Difference& d, bool with_file) {
  const std::string prefix = with_file ? d.file + ": " : "";
  switch (d.kind) {
    case Kind::missing_file:
      return prefix + "missing in ACTUAL";
    case Kind::unreadable:
      return prefix + "unreadable: " + d.detail;
    case Kind::missing_column:
      return prefix + fmt::format("column {} missing in ACTUAL", d.column);
    case Kind::extra_column:
      return prefix + fmt::format("extra column {} in ACTUAL (not in EXPECTED)", d.column);
    case Kind::column_order:
      return prefix + fmt::format("columns in another order: expected {}, actual {}", d.expected, d.actual);
    case Kind::row_count:
      return prefix + fmt::format("row count: expected {} data rows, actual {}", d.expected, d.actual);
    case Kind::line_count:
      return prefix + fmt::format("line count: expected {} lines, actual {}", d.expected, d.actual);
    case Kind::missing_key:
      return prefix + fmt::format("key {} missing in ACTUAL (expected {})", d.column, d.expected);
    case Kind::extra_key:
      return prefix + fmt::format("extra key {} in ACTUAL (actual {})", d.column, d.actual);
    case Kind::type:
      return prefix + fmt::format("{}: {}: expected {}, actual {}", d.column.empty() ? "(top level)" : d.column, d.detail,
                                  d.expected, d.actual);
    case Kind::value:
    case Kind::text:
      break;
  }
  std::string where;
  if (!d.column.empty()) where = "column " + d.column;  // JSON key paths go here too
  if (d.row > 0) {
    const bool yaml = file_kind(d.file) == FileKind::yaml;
    where += fmt::format("{}{} {}", where.empty() ? "" : ", ", yaml ? "line" : "row", d.row);
  }
  if (file_kind(d.file) == FileKind::json && !d.column.empty()) where = d.column;
  if (!where.empty()) where += ": ";
  if (d.kind == Kind::text) {
    return prefix + where + fmt::format("expected {}, actual {}", quoted(d.expected), quoted(d.actual));
  }
  const double x = d.excess();
  return prefix + where +
         fmt::format("expected {}, actual {}, |diff| {} > tolerance {} ({:.3g}× tolerance)", d.expected, d.actual,
                     d.deviation, d.tolerance, x);
}

std::size_t CompareReport::differing() const {
  return static_cast<std::size_t>(std::count_if(files.begin(), files.end(), [](const FileResult& f) { return f.differs(); }));
}

CompareReport compare_results(const fs::path& expected, const fs::path& actual, const CompareOptions& options) {
  for (const auto& [name, v] : {std::pair{"rtol", options.rtol}, std::pair{"atol", options.atol}}) {
    if (!(v >= 0.0) || !std::isfinite(v)) throw ConfigError(fmt::format("compare: {} must be a finite number >= 0, got {}", name, v));
  }
  std::error_code ec;
  if (!fs::exists(expected, ec)) throw ConfigError(fmt::format("compare: EXPECTED {} does not exist", expected.string()));
  if (!fs::exists(actual, ec)) throw ConfigError(fmt::format("compare: ACTUAL {} does not exist", actual.string()));
  const bool e_dir = fs::is_directory(expected), a_dir = fs::is_directory(actual);
  if (e_dir != a_dir) {
    throw ConfigError(fmt::format("compare: {} is a {} but {} is a {}; give two directories or two files", expected.string(),
                                  e_dir ? "directory" : "file", actual.string(), a_dir ? "directory" : "file"));
  }
  CompareReport report;
  report.options = options;
  if (!e_dir) {
    FileResult result;
    result.file = expected.filename().generic_string();
    result.kind = file_kind(result.file);
    if (result.kind == FileKind::other) result.kind = file_kind(actual.filename().generic_string());
    if (result.kind == FileKind::other) {
      report.skipped.push_back(result.file);
      return report;
    }
    compare_file(expected, actual, result, options);
    report.files.push_back(std::move(result));
    return report;
  }
  const auto e_files = list_files(expected, "EXPECTED");
  const auto a_files = list_files(actual, "ACTUAL");
  for (const auto& rel : e_files) {
    if (is_provenance(rel)) {
      report.provenance.push_back(rel);
      continue;
    }
    if (ignored(options, rel)) {
      report.ignored.push_back(rel);
      continue;
    }
    FileResult result;
    result.file = rel;
    result.kind = file_kind(rel);
    if (result.kind == FileKind::other) {
      report.skipped.push_back(rel);
      continue;
    }
    compare_file(expected / rel, actual / rel, result, options);
    report.files.push_back(std::move(result));
  }
  const std::set<std::string> in_e(e_files.begin(), e_files.end());
  for (const auto& rel : a_files) {
    if (in_e.count(rel) || is_provenance(rel)) continue;
    if (ignored(options, rel)) {
      report.ignored.push_back(rel);
    } else {
      report.only_in_actual.push_back(rel);
    }
  }
  std::sort(report.ignored.begin(), report.ignored.end());
  return report;
}

std::string format_report(const CompareReport& report, std::size_t max_rows, bool verbose) {
  std::string out;
  for (const auto& f : report.files) {
    if (!f.differs()) {
      if (verbose) {
        out += fmt::format("same {}: {} values, {} not bit-identical", f.file, f.values, f.not_identical);
        if (f.has_closest) {
          std::string where = f.closest.column;
          if (f.closest.row > 0) where += fmt::format("{}row {}", where.empty() ? "" : " ", f.closest.row);
          out += fmt::format(", max |diff| {}, max relative {}; closest to tolerance: {} ({:.3g}× tolerance)", f.max_abs_diff,
                             f.max_rel_diff, where, f.closest.excess());
        }
        out += "\n";
      }
      continue;
    }
    std::size_t structural = 0;
    for (const auto& d : f.differences) structural += d.structural() ? 1 : 0;
    const std::size_t values = f.differences.size() - structural;
    if (f.differences.size() == 1 && f.differences.front().kind == Kind::missing_file) {
      out += fmt::format("DIFF {}: missing in ACTUAL\n", f.file);
      continue;
    }
    std::string counts;
    if (structural > 0) counts += fmt::format("{} structural difference{}", structural, structural == 1 ? "" : "s");
    if (values > 0) {
      counts += fmt::format("{}{} of {} {} differ", counts.empty() ? "" : ", ", values, f.values,
                            f.kind == FileKind::yaml ? "lines" : "values");
    }
    out += fmt::format("DIFF {}: {}, worst first (rtol {}, atol {})\n", f.file, counts, report.options.rtol, report.options.atol);
    const std::size_t shown = std::min(max_rows, f.differences.size());
    for (std::size_t i = 0; i < shown; ++i) out += "  " + describe(f.differences[i], false) + "\n";
    if (f.differences.size() > shown) out += fmt::format("  ... and {} more differences in {}\n", f.differences.size() - shown, f.file);
  }
  const std::size_t listed = std::max<std::size_t>(max_rows, 1);
  for (const auto& f : report.files) {
    if (f.added.empty()) continue;
    std::vector<std::string> names;
    for (const auto& d : f.added) names.push_back(d.column);
    const char* what = f.kind == FileKind::json ? "key" : "column";
    out += fmt::format("note: {}: {} {}{} added in ACTUAL (a schema change, accepted; --strict fails on it): {}\n", f.file,
                       names.size(), what, names.size() == 1 ? "" : "s", some(names, listed));
  }
  if (!report.only_in_actual.empty()) {
    out += fmt::format("note: {} file{} only in ACTUAL (not compared, not a difference): {}\n", report.only_in_actual.size(),
                       report.only_in_actual.size() == 1 ? "" : "s", some(report.only_in_actual, listed));
  }
  if (!report.skipped.empty()) {
    out += fmt::format("note: {} file{} of EXPECTED skipped (not CSV, JSON or YAML): {}\n", report.skipped.size(),
                       report.skipped.size() == 1 ? "" : "s", some(report.skipped, listed));
  }
  if (!report.provenance.empty()) {
    out += fmt::format("note: {} provenance file{} of EXPECTED not compared (build, machine, times: they differ between "
                       "identical runs)\n", report.provenance.size(), report.provenance.size() == 1 ? "" : "s");
  }
  if (!report.ignored.empty()) {
    out += fmt::format("note: {} file{} ignored (--ignore): {}\n", report.ignored.size(), report.ignored.size() == 1 ? "" : "s",
                       some(report.ignored, listed));
  }
  out += fmt::format("compare: {} files, {} differ\n", report.files.size(), report.differing());
  if (report.files.empty()) out += "compare: FAILED: nothing compared (EXPECTED holds no CSV, JSON or YAML file that is not ignored)\n";
  return out;
}

}  // namespace fdcmac
