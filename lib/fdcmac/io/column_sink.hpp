// ColumnSink: rows of named columns, each column declared once, where its value is written.
//
// A writer (the recorder, a controller, a plant option) calls put(name, unit, doc, value) for
// every column of a row, in order. The first row — a declaration pass whose values are dropped —
// fixes the schema (names into the Table, units and doc lines kept here for docs/outputs.md);
// every later row must put the same names in the same order, or the sink throws
// std::logic_error. So a column's name and its value sit in one call and cannot drift apart.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "fdcmac/io/table.hpp"

namespace fdcmac {

struct ColumnDecl {
  std::string name;  // with the unit in it (`rms_tau_1_Nm`)
  std::string unit;  // as docs/outputs.md shows it (`N·m`, `count`, `—`)
  std::string doc;   // one line: what the value is
};

class ColumnSink {
 public:
  // Rows are appended to `table`; its columns are set by the declaration pass.
  explicit ColumnSink(Table& table) : table_(table) {}

  // The next row declares the schema: put() records the columns, values are dropped.
  void begin_declaration() {
    declaring_ = true;
    schema_.clear();
    table_.columns.clear();
    k_ = 0;
  }

  void put(std::string_view name, std::string_view unit, std::string_view doc, double value) {
    if (declaring_) {
      declare(name, unit, doc);
      return;
    }
    if (k_ >= schema_.size() || schema_[k_].name != name) mismatch(name);
    ++k_;
    table_.values.push_back(value);
  }

  // Ends a row (or the declaration pass); a row must hold every declared column.
  void end_row() {
    if (declaring_) {
      declaring_ = false;
      return;
    }
    if (k_ != schema_.size()) {
      throw std::logic_error("ColumnSink: a row of " + std::to_string(k_) + " columns, the schema has " +
                             std::to_string(schema_.size()));
    }
    k_ = 0;
  }

  const std::vector<ColumnDecl>& schema() const { return schema_; }
  Table& table() { return table_; }

 private:
  [[gnu::noinline]] void declare(std::string_view name, std::string_view unit, std::string_view doc) {
    schema_.push_back({std::string(name), std::string(unit), std::string(doc)});
    table_.columns.emplace_back(name);
  }

  [[noreturn, gnu::noinline]] void mismatch(std::string_view name) const {
    throw std::logic_error("ColumnSink: column " + std::to_string(k_ + 1) + " is '" + std::string(name) + "', the schema has '" +
                           (k_ < schema_.size() ? schema_[k_].name : std::string("(none)")) + "'");
  }

  Table& table_;
  std::vector<ColumnDecl> schema_;
  std::size_t k_ = 0;               // next column of the row
  bool declaring_ = false;
};

// The names `<prefix><j><suffix>` of a per-joint column, j = 1 … joints.
inline std::vector<std::string> joint_column_names(const std::string& prefix, int joints, const std::string& suffix) {
  std::vector<std::string> names;
  for (int j = 1; j <= joints; ++j) names.push_back(prefix + std::to_string(j) + suffix);
  return names;
}

// One column per joint: names[j] = v(j), each in `unit` with `doc`.
template <class Vec>
void put_joints(ColumnSink& out, const std::vector<std::string>& names, const Vec& v, std::string_view unit, std::string_view doc) {
  for (std::size_t j = 0; j < names.size(); ++j) out.put(names[j], unit, doc, v(static_cast<std::ptrdiff_t>(j)));
}

}  // namespace fdcmac
