#include "fdcmac/io/csv.hpp"

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

using namespace fdcmac;
using Catch::Matchers::Contains;

TEST_CASE("csv: the reader handles quoted cells, doubled quotes, CRLF and a missing final newline", "[compare][io]") {
  using Rows = std::vector<std::vector<std::string>>;
  CHECK(parse_csv("a,b\n1,2\n") == Rows{{"a", "b"}, {"1", "2"}});
  CHECK(parse_csv("a,b\r\n1,2") == Rows{{"a", "b"}, {"1", "2"}});
  CHECK(parse_csv("run_dir,x\n\"p=0,g=1\",\"say \"\"hi\"\"\"\n") == Rows{{"run_dir", "x"}, {"p=0,g=1", "say \"hi\""}});
  CHECK(parse_csv("a,b\n,\n") == Rows{{"a", "b"}, {"", ""}});
  CHECK(parse_csv("a\n\"two\nlines\"\n") == Rows{{"a"}, {"two\nlines"}});
  CHECK(parse_csv("") == Rows{});
  CHECK_THROWS_WITH(parse_csv("a\n\"open\n"), Contains("line 2: a quoted cell is not closed"));
  double v = 0;
  CHECK((parse_number("1e-07", v) && v == 1e-7));
  CHECK((parse_number("+3", v) && v == 3));
  CHECK((parse_number("nan", v) && std::isnan(v)));
  CHECK((parse_number("-inf", v) && std::isinf(v) && v < 0));
  CHECK_FALSE(parse_number("", v));
  CHECK_FALSE(parse_number("0.5x", v));
  CHECK_FALSE(parse_number("ok", v));
  CHECK_FALSE(parse_number("+", v));
}

TEST_CASE("csv: the writer quotes only cells that need it, and the reader gives every cell back", "[io]") {
  CHECK(csv_cell("plain") == "plain");
  CHECK(csv_cell("payload=0,gain=1") == "\"payload=0,gain=1\"");
  CHECK(csv_cell("say \"hi\"") == "\"say \"\"hi\"\"\"");
  CHECK(csv_cell("two\nlines") == "\"two\nlines\"");
  const std::vector<std::string> cells{"plain", "a,b", "q\"q", "two\nlines", "", "cr\r"};
  std::string line;
  for (std::size_t i = 0; i < cells.size(); ++i) line += (i ? "," : "") + csv_cell(cells[i]);
  CHECK(parse_csv(line + "\n") == std::vector<std::vector<std::string>>{cells});
}

TEST_CASE("csv: numbers are written in shortest round-trip form, whole ones without a fraction", "[io]") {
  Table t;
  t.columns = {"iteration", "x_m"};
  t.values = {1, 0.1, 2, 1e-7, 3, std::numeric_limits<double>::quiet_NaN(), 4, 1e16};  // 1e16: beyond the whole-number form
  CHECK(to_csv(t) == "iteration,x_m\n1,0.1\n2,1e-07\n3,nan\n4,1e+16\n");
}

TEST_CASE("csv: a table must have a header and rows of as many cells", "[io]") {
  const CsvRows ok = parse_csv_rows("a,b\n1,2\n3,4\n");
  CHECK(ok.header == std::vector<std::string>{"a", "b"});
  CHECK(ok.rows == std::vector<std::vector<std::string>>{{"1", "2"}, {"3", "4"}});
  CHECK(parse_csv_rows("a,b\n").rows.empty());
  CHECK_THROWS_WITH(parse_csv_rows(""), "no header line");
  CHECK_THROWS_WITH(parse_csv_rows("a,b\n1,2\nx\n"), "data row 2 has 1 cells for 2 columns");
  CHECK_THROWS_WITH(parse_csv_rows("a,b\n1,\"2\n"), Contains("a quoted cell is not closed"));
}
