#include "fdcmac/io/config_schema.hpp"

#include <cmath>

namespace fdcmac {

std::string number_text(double v) { return fmt::format("{}", v); }

std::string yaml_quoted(const std::string& text) {
  std::string out = "\"";
  for (const char ch : text) {
    const auto u = static_cast<unsigned char>(ch);
    if (ch == '"' || ch == '\\') {
      out += '\\';
      out += ch;
    } else if (u < 0x20 || u == 0x7f) {
      out += fmt::format("\\x{:02x}", u);
    } else {
      out += ch;
    }
  }
  return out + "\"";
}

std::string range_text(const NumberRange& r) {
  const bool has_lo = r.lo > -1e307;
  const bool has_hi = r.hi < 1e307;
  if (has_lo && has_hi) return fmt::format("{}{}, {}{}", r.lo_open ? "(" : "[", r.lo, r.hi, r.hi_open ? ")" : "]");
  if (has_lo) return fmt::format("{} {}", r.lo_open ? ">" : "≥", r.lo);
  if (has_hi) return fmt::format("{} {}", r.hi_open ? "<" : "≤", r.hi);
  return "any";
}

std::string key_table(const std::vector<KeyDoc>& rows) {
  std::string s = "| key | meaning | unit | default | range |\n|---|---|---|---|---|\n";
  for (const auto& r : rows) s += fmt::format("| `{}` | {} | {} | {} | {} |\n", r.key, r.meaning, r.unit, r.default_text, r.range);
  return s;
}

Eigen::MatrixXd read_matrix(MapReader& r, const std::string& key, const Eigen::MatrixXd& fallback) {
  const YAML::Node node = r.raw(key);
  if (!node.IsDefined() || node.IsNull()) return fallback;
  const auto rows = fallback.rows(), cols = fallback.cols();
  const std::string expected = fmt::format("a number s (for s·I) or a {}×{} list of lists of numbers", rows, cols);
  double v = 0.0;
  if (node.IsScalar()) {
    if (!YAML::convert<double>::decode(node, v) || !std::isfinite(v)) r.fail(key, fmt::format("expected {}, got '{}'", expected, node.Scalar()));
    return v * Eigen::MatrixXd::Identity(rows, cols);
  }
  Eigen::MatrixXd m(rows, cols);
  bool ok = node.IsSequence() && static_cast<Eigen::Index>(node.size()) == rows;
  for (Eigen::Index i = 0; ok && i < rows; ++i) {
    const YAML::Node row = node[static_cast<std::size_t>(i)];
    ok = row.IsSequence() && static_cast<Eigen::Index>(row.size()) == cols;
    for (Eigen::Index j = 0; ok && j < cols; ++j) {
      ok = row[static_cast<std::size_t>(j)].IsScalar() && YAML::convert<double>::decode(row[static_cast<std::size_t>(j)], v) && std::isfinite(v);
      m(i, j) = v;
    }
  }
  if (!ok) r.fail(key, "expected " + expected);
  return m;
}

}  // namespace fdcmac
