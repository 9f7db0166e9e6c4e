#include "fdcmac/io/column_sink.hpp"

#include <catch2/catch.hpp>

using namespace fdcmac;

TEST_CASE("column sink: the declaration pass fixes the schema and drops its values", "[columns]") {
  Table t;
  ColumnSink sink(t);
  sink.begin_declaration();
  sink.put("a_m", "m", "first", 1.0);
  sink.put("b_s", "s", "second", 2.0);
  sink.end_row();
  CHECK(t.columns == std::vector<std::string>{"a_m", "b_s"});
  CHECK(t.values.empty());
  REQUIRE(sink.schema().size() == 2);
  CHECK(sink.schema()[1].unit == "s");
  CHECK(sink.schema()[1].doc == "second");
  for (double v : {3.0, 5.0}) {
    sink.put("a_m", "m", "first", v);
    sink.put("b_s", "s", "second", -v);
    sink.end_row();
  }
  CHECK(t.rows() == 2);
  CHECK(t.values == std::vector<double>{3.0, -3.0, 5.0, -5.0});
}

TEST_CASE("column sink: a row whose names or count differ from the schema is refused", "[columns]") {
  Table t;
  ColumnSink sink(t);
  sink.begin_declaration();
  sink.put("a_m", "m", "first", 0.0);
  sink.put("b_s", "s", "second", 0.0);
  sink.end_row();
  CHECK_THROWS_AS(sink.put("b_s", "s", "second", 1.0), std::logic_error);  // out of order
  ColumnSink short_rows(t);
  short_rows.begin_declaration();
  short_rows.put("a_m", "m", "first", 0.0);
  short_rows.end_row();
  CHECK_THROWS_AS((short_rows.put("a_m", "m", "first", 1.0), short_rows.put("extra", "m", "x", 1.0)), std::logic_error);
  ColumnSink missing(t);
  missing.begin_declaration();
  missing.put("a_m", "m", "first", 0.0);
  missing.put("b_s", "s", "second", 0.0);
  missing.end_row();
  missing.put("a_m", "m", "first", 1.0);
  CHECK_THROWS_AS(missing.end_row(), std::logic_error);
}
