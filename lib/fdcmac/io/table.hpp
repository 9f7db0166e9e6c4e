// A rectangular table of doubles with named columns: what a run records (iterations, trace)
// before it is written as CSV.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

namespace fdcmac {

struct Table {
  std::vector<std::string> columns;
  std::vector<double> values;  // row-major

  std::size_t rows() const { return columns.empty() ? 0 : values.size() / columns.size(); }
  double at(std::size_t row, std::size_t col) const { return values[row * columns.size() + col]; }
  void reserve_rows(std::size_t n) { values.reserve(n * columns.size()); }
  // Index of a column by name, or columns.size() when absent.
  std::size_t column(const std::string& name) const {
    for (std::size_t i = 0; i < columns.size(); ++i) {
      if (columns[i] == name) return i;
    }
    return columns.size();
  }
};

}  // namespace fdcmac
