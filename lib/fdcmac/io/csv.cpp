#include "fdcmac/io/csv.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <stdexcept>

#include <fmt/compile.h>
#include <fmt/format.h>

namespace fdcmac {

namespace {

// The decimal digits of n (< 10^20), right-aligned to `end`; returns where they start.
char* digits_before(char* end, std::uint64_t n) {
  static constexpr char kPairs[] =
      "00010203040506070809101112131415161718192021222324252627282930313233343536373839404142434445464748495051525354555657585960616263646566676869"
      "707172737475767778798081828384858687888990919293949596979899";
  while (n >= 100) {
    const std::size_t two = static_cast<std::size_t>(n % 100) * 2;
    n /= 100;
    *--end = kPairs[two + 1];
    *--end = kPairs[two];
  }
  if (n >= 10) {
    *--end = kPairs[n * 2 + 1];
    *--end = kPairs[n * 2];
  } else {
    *--end = static_cast<char>('0' + n);
  }
  return end;
}

// v as fmt::format("{}", v) writes it, at p (room for kMaxCell characters); returns the end.
// Finite v: the shortest digits that round-trip (Dragonbox, fmt's own), placed as fmt places
// them: exponent form d[.ddd]e±XX when the decimal exponent is < -4 or >= 16, else fixed.
// Written here because fmt's general writer costs twice the digits' search (a trace cell each).
constexpr std::size_t kMaxCell = 32;
char* write_number(char* p, double v) {
  if (!std::isfinite(v)) return fmt::format_to(p, FMT_COMPILE("{}"), v);
  if (v == std::floor(v) && std::abs(v) < 1e15) {  // whole numbers (iteration, counters) without a fraction
    return fmt::format_to(p, FMT_COMPILE("{}"), static_cast<long long>(v));
  }
  if (std::signbit(v)) *p++ = '-';
  const auto dec = fmt::detail::dragonbox::to_decimal(std::abs(v));
  char buf[24];
  char* const end = buf + sizeof buf;
  const char* first = digits_before(end, dec.significand);
  const int size = static_cast<int>(end - first);
  const int output_exp = dec.exponent + size - 1;
  if (output_exp < -4 || output_exp >= 16) {
    *p++ = *first++;
    if (size > 1) {
      *p++ = '.';
      std::memcpy(p, first, static_cast<std::size_t>(size - 1));
      p += size - 1;
    }
    *p++ = 'e';
    *p++ = output_exp < 0 ? '-' : '+';
    const int e = std::abs(output_exp);
    char* exp_first = digits_before(end, static_cast<std::uint64_t>(e));
    if (e < 10) *p++ = '0';
    std::memcpy(p, exp_first, static_cast<std::size_t>(end - exp_first));
    return p + (end - exp_first);
  }
  const int point = dec.exponent + size;  // digits before the decimal point
  if (dec.exponent >= 0) {
    std::memcpy(p, first, static_cast<std::size_t>(size));
    std::memset(p + size, '0', static_cast<std::size_t>(dec.exponent));
    return p + size + dec.exponent;
  }
  if (point > 0) {
    std::memcpy(p, first, static_cast<std::size_t>(point));
    p[point] = '.';
    std::memcpy(p + point + 1, first + point, static_cast<std::size_t>(size - point));
    return p + size + 1;
  }
  *p++ = '0';
  *p++ = '.';
  std::memset(p, '0', static_cast<std::size_t>(-point));
  std::memcpy(p - point, first, static_cast<std::size_t>(size));
  return p - point + size;
}

}  // namespace

std::string to_csv(const Table& table) {
  fmt::memory_buffer out;
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    fmt::format_to(std::back_inserter(out), "{}{}", c ? "," : "", table.columns[c]);
  }
  out.push_back('\n');
  const std::size_t n = table.columns.size();
  out.reserve(out.size() + table.values.size() * 20 + kMaxCell * n);  // a trace's cells: ≈ 18 characters
  for (std::size_t r = 0; r < table.rows(); ++r) {
    // One row at a time into reserved room (a cell is at most kMaxCell characters and its comma).
    const std::size_t start = out.size();
    out.resize(start + n * (kMaxCell + 1) + 1);
    char* const row = out.data() + start;
    char* p = row;
    for (std::size_t c = 0; c < n; ++c) {
      if (c) *p++ = ',';
      p = write_number(p, table.values[r * n + c]);
    }
    *p++ = '\n';
    out.resize(start + static_cast<std::size_t>(p - row));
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
