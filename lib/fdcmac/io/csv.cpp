#include "fdcmac/io/csv.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

#include <fmt/compile.h>
#include <fmt/format.h>

namespace fdcmac {

std::string to_csv(const Table& table) {
  fmt::memory_buffer out;
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    fmt::format_to(std::back_inserter(out), "{}{}", c ? "," : "", table.columns[c]);
  }
  out.push_back('\n');
  const std::size_t n = table.columns.size();
  for (std::size_t r = 0; r < table.rows(); ++r) {
    for (std::size_t c = 0; c < n; ++c) {
      const double v = table.values[r * n + c];
      if (c) out.push_back(',');
      // Whole numbers (iteration, counters) print without a fraction; NaN as "nan".
      // Into the buffer directly (fmt::appender) with the format compiled: the same text as
      // fmt::format("{}", v), without parsing "{}" or copying char by char for every cell.
      if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15) {
        fmt::format_to(fmt::appender(out), FMT_COMPILE("{}"), static_cast<long long>(v));
      } else {
        fmt::format_to(fmt::appender(out), FMT_COMPILE("{}"), v);
      }
    }
    out.push_back('\n');
  }
  return fmt::to_string(out);
}

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\n\r") == std::string::npos) return text;
  std::string out = "\"";
  for (char ch : text) {
    if (ch == '"') out += '"';
    out += ch;
  }
  return out + "\"";
}

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string cell;
  bool quoted_cell = false, in_quotes = false, row_open = false;
  std::size_t line = 1, quote_line = 0;
  auto end_row = [&] {
    row.push_back(std::move(cell));
    cell.clear();
    rows.push_back(std::move(row));
    row.clear();
    row_open = quoted_cell = false;
  };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char ch = text[i];
    if (in_quotes) {
      if (ch == '"') {
        if (i + 1 < text.size() && text[i + 1] == '"') {
          cell += '"';
          ++i;
        } else {
          in_quotes = false;
        }
      } else {
        if (ch == '\n') ++line;
        cell += ch;
      }
      continue;
    }
    switch (ch) {
      case '"':
        // A quote opens a quoted cell at its start; elsewhere it is taken literally.
        if (cell.empty() && !quoted_cell) {
          in_quotes = quoted_cell = row_open = true;
          quote_line = line;
        } else {
          cell += ch;
        }
        break;
      case ',':
        row.push_back(std::move(cell));
        cell.clear();
        quoted_cell = false;
        row_open = true;
        break;
      case '\r':
        if (i + 1 < text.size() && text[i + 1] == '\n') break;
        cell += ch;
        row_open = true;
        break;
      case '\n':
        end_row();
        ++line;
        break;
      default:
        cell += ch;
        row_open = true;
    }
  }
  if (in_quotes) throw std::runtime_error(fmt::format("line {}: a quoted cell is not closed", quote_line));
  if (row_open || !cell.empty()) end_row();
  return rows;
}

bool parse_number(const std::string& text, double& value) {
  if (text.empty()) return false;
  const char* first = text.data();
  const char* last = text.data() + text.size();
  if (*first == '+') ++first;  // from_chars rejects a leading '+'
  if (first == last) return false;
  const auto [ptr, ec] = std::from_chars(first, last, value);
  return ec == std::errc() && ptr == last;
}

CsvRows parse_csv_rows(const std::string& text) {
  auto all = parse_csv(text);
  if (all.empty()) throw std::runtime_error("no header line");
  CsvRows out;
  out.header = std::move(all.front());
  out.rows.assign(std::make_move_iterator(all.begin() + 1), std::make_move_iterator(all.end()));
  for (std::size_t r = 0; r < out.rows.size(); ++r) {
    if (out.rows[r].size() != out.header.size()) {
      throw std::runtime_error(fmt::format("data row {} has {} cells for {} columns", r + 1, out.rows[r].size(), out.header.size()));
    }
  }
  return out;
}

}  // namespace fdcmac
