// CSV, RFC 4180: the one writer and the one reader of every CSV file fdcmac writes (iterations,
// trace, sweep tables) or reads back (merge, resume, compare).
//
// Writing: one header line, comma-separated, numbers in shortest round-trip form (fmt "{}"), so
// pandas, gnuplot and spreadsheets read it as is and nothing is lost; a text cell with a comma,
// quote or line break is quoted, quotes doubled.
// Reading: "quoted, cells" with "" for a quote; a line break inside quotes is part of the cell;
// \r\n accepted; a final line break ends the last row.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include "fdcmac/io/table.hpp"

namespace fdcmac {

std::string to_csv(const Table& table);

// One cell as written: quoted when it holds a comma, quote or line break, quotes doubled.
std::string csv_cell(const std::string& text);

// A CSV text as rows of cells; the first row is the header. Throws std::runtime_error
// "line N: a quoted cell is not closed".
std::vector<std::vector<std::string>> parse_csv(const std::string& text);

// A CSV text with a header and data rows of exactly as many cells.
struct CsvRows {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;  // data rows, without the header

  // Index of a column by name, or header.size() when absent (as Table::column).
  std::size_t column(const std::string& name) const {
    std::size_t c = 0;
    while (c < header.size() && header[c] != name) ++c;
    return c;
  }
};
// parse_csv, then checks the shape; throws std::runtime_error "no header line" or "data row R
// has N cells for M columns" (R 1-based).
CsvRows parse_csv_rows(const std::string& text);

// True when `text` is a whole number text: decimal, exponent, nan, inf (optionally signed).
bool parse_number(const std::string& text, double& value);

}  // namespace fdcmac
