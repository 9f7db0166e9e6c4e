// Reading a controller's declared columns in a test: names and values of one row, as the
// recorder would write them.
#pragma once

#include <string>
#include <vector>

#include "fdcmac/control/controller.hpp"
#include "fdcmac/io/column_sink.hpp"

namespace fdcmac::test {

struct ColumnRow {
  std::vector<std::string> names;
  std::vector<double> values;
};

// One row written by `write(sink)` after its declaration pass.
template <class Write>
ColumnRow column_row(Write write) {
  Table table;
  ColumnSink sink(table);
  sink.begin_declaration();
  write(sink);
  sink.end_row();
  write(sink);
  sink.end_row();
  return {table.columns, table.values};
}

inline ColumnRow trace_row(const Controller& c) {
  return column_row([&c](ColumnSink& s) { c.trace_columns(s); });
}
// The lap's row, as at the end of a lap; then the controller starts its next lap's counts.
template <class Model>
ColumnRow take_lap_row(ControllerT<Model>& c) {
  ColumnRow row = column_row([&c](ColumnSink& s) { c.lap_columns(s); });
  c.start_lap();
  return row;
}
inline std::vector<std::string> lap_column_names(const Controller& c) {
  return column_row([&c](ColumnSink& s) { c.lap_columns(s); }).names;
}

}  // namespace fdcmac::test
