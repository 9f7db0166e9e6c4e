#include "fdcmac/io/csv.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include <fmt/format.h>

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

TEST_CASE("csv: every number cell is fmt's \"{}\" of the value (whole ones as integers) and reads back exactly", "[io]") {
  // The writer places Dragonbox's digits itself; fmt::format("{}", v) is the reference. Values:
  // random bit patterns (every exponent, subnormals), random values of a trace's size, and the
  // edges of the forms: the fixed/exponent switches at 1e-5 | 1e-4 and 1e16, the whole-number
  // cut at 1e15, one-digit significands, the extremes, ±0, ±inf, NaN; then every digit count at
  // every place of the point.
  std::vector<double> values = {0.0, -0.0, 1e-5, 9.999999999999999e-5, 1e-4, 0.00012345, -0.001, 0.5, 1.5, 123.456, 1e15, -1e15,
                                1e15 + 0.5, 1.2345e15, 9999999999999998.0, 1e16, 1.5e16, 1e17, 1e22, 1e100, 1e300, 1e-300,
                                std::numeric_limits<double>::max(), std::numeric_limits<double>::min(),
                                std::numeric_limits<double>::denorm_min(), std::numeric_limits<double>::epsilon(),
                                std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                                std::numeric_limits<double>::quiet_NaN(), 2.647170173743776, -3.0000000000000004};
  std::mt19937_64 engine(20261224);
  for (int i = 0; i < 20000; ++i) {
    const std::uint64_t bits = engine();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    values.push_back(v);
    values.push_back(std::ldexp(static_cast<double>(engine() >> 11), -53 - static_cast<int>(engine() % 40)) * ((i % 2) ? 1.0 : -7.0));
  }
  // Every digit count at every place of the point: d-digit significands (the writer's 8-digit
  // blocks and their edges: 10^d − 1, 10^d, 10^d + 1 and random ones) times 10^e, and the same
  // whole numbers, which take the integer form.
  for (int d = 1; d <= 17; ++d) {
    const auto ten = static_cast<std::uint64_t>(std::pow(10.0, d - 1));
    std::vector<std::uint64_t> significands = {ten, ten + 1, 10 * ten - 1};
    for (int i = 0; i < 20; ++i) significands.push_back(ten + engine() % (9 * ten));
    for (const std::uint64_t s : significands) {
      for (int e = -22; e <= 4; ++e) values.push_back(std::stod(std::to_string(s) + "e" + std::to_string(e)));
      values.push_back(-static_cast<double>(s));
    }
  }
  Table t;
  t.columns = {"v"};
  t.values = values;
  const std::vector<std::vector<std::string>> rows = parse_csv(to_csv(t));
  REQUIRE(rows.size() == values.size() + 1);
  for (std::size_t i = 0; i < values.size(); ++i) {
    const double v = values[i];
    const bool whole = std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15;
    const std::string expected = whole ? fmt::format("{}", static_cast<long long>(v)) : fmt::format("{}", v);
    if (rows[i + 1][0] != expected) FAIL("cell " << i << ": " << rows[i + 1][0] << ", fmt writes " << expected);
    double back = 0.0;
    REQUIRE(parse_number(rows[i + 1][0], back));
    if (!(std::isnan(v) ? std::isnan(back) : back == v)) FAIL("cell " << i << " reads back as another number");
  }
}

TEST_CASE("csv: a table must have a header and rows of as many cells", "[io]") {
  const CsvRows ok = parse_csv_rows("a,b\n1,2\n3,4\n");
  CHECK(ok.header == std::vector<std::string>{"a", "b"});
  CHECK(ok.rows == std::vector<std::vector<std::string>>{{"1", "2"}, {"3", "4"}});
  // A column by name, or the column count when absent (as Table::column).
  CHECK(ok.column("a") == 0);
  CHECK(ok.column("b") == 1);
  CHECK(ok.column("c") == 2);
  CHECK(parse_csv_rows("a,b\n").rows.empty());
  CHECK_THROWS_WITH(parse_csv_rows(""), "no header line");
  CHECK_THROWS_WITH(parse_csv_rows("a,b\n1,2\nx\n"), "data row 2 has 1 cells for 2 columns");
  CHECK_THROWS_WITH(parse_csv_rows("a,b\n1,\"2\n"), Contains("a quoted cell is not closed"));
}
