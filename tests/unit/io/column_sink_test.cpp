#include "fdcmac/io/column_sink.hpp"

#include <catch2/catch.hpp>

using namespace fdcmac;

namespace {

// A row of two columns, a_m = v and b_s = −v.
void put_row(ColumnSink& sink, double v) {
  sink.put("a_m", "m", "first", v);
  sink.put("b_s", "s", "second", -v);
  sink.end_row();
}

void declare(ColumnSink& sink) {
  sink.begin_declaration();
  put_row(sink, 1.0);
}

}  // namespace

TEST_CASE("column sink: the declaration pass fixes the schema and drops its values", "[columns]") {
  Table t;
  ColumnSink sink(t);
  declare(sink);
  CHECK(t.columns == std::vector<std::string>{"a_m", "b_s"});
  CHECK(t.values.empty());
  REQUIRE(sink.schema().size() == 2);
  CHECK(sink.schema()[1].unit == "s");
  CHECK(sink.schema()[1].doc == "second");
  put_row(sink, 3.0);
  put_row(sink, 5.0);
  CHECK(t.rows() == 2);
  CHECK(t.values == std::vector<double>{3.0, -3.0, 5.0, -5.0});
}

TEST_CASE("column sink: a row whose names or count differ from the schema is refused", "[columns]") {
  Table t;
  ColumnSink out_of_order(t);
  declare(out_of_order);
  CHECK_THROWS_AS(out_of_order.put("b_s", "s", "second", 1.0), std::logic_error);
  ColumnSink too_long(t);
  declare(too_long);
  too_long.put("a_m", "m", "first", 1.0);
  too_long.put("b_s", "s", "second", 1.0);
  CHECK_THROWS_AS(too_long.put("extra_m", "m", "x", 1.0), std::logic_error);
  ColumnSink too_short(t);
  declare(too_short);
  too_short.put("a_m", "m", "first", 1.0);
  CHECK_THROWS_AS(too_short.end_row(), std::logic_error);
}
