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

// The four digits of 0 … 9999, leading zeros included, one after another.
struct Quads {
  char digits[4 * 10000];
};
constexpr Quads make_quads() {
  Quads q{};
  for (int i = 0; i < 10000; ++i) {
    q.digits[4 * i] = static_cast<char>('0' + i / 1000);
    q.digits[4 * i + 1] = static_cast<char>('0' + i / 100 % 10);
    q.digits[4 * i + 2] = static_cast<char>('0' + i / 10 % 10);
    q.digits[4 * i + 3] = static_cast<char>('0' + i % 10);
  }
  return q;
}
constexpr Quads kQuads = make_quads();

// The eight digits of x < 10^8, leading zeros included, at p: x/10^4 in 32.32 fixed point, rounded
// up (its error, < 1500·2^-32, stays below the 10^-4 that would change a digit; checked for every
// x < 10^8 when written); its integer part is the first four digits, its fraction times 10^4 the
// last four.
void write_eight(char* p, std::uint32_t x) {
  std::uint64_t y = ((std::uint64_t{x} * 28147497672u) >> 16) + 1;
  std::memcpy(p, kQuads.digits + 4 * (y >> 32), 4);
  y = (y & 0xffffffffu) * 10000;
  std::memcpy(p + 4, kQuads.digits + 4 * (y >> 32), 4);
}

// The decimal digits of n < 10^17, the `size` = count_digits(n) of them, at p … p + size. It
// writes 24 characters at p: the rest is scratch, which the caller overwrites or leaves past
// the cell's end.
constexpr std::size_t kDigitsWritten = 24;
void write_digits(char* p, std::uint64_t n, int size) {
  char buf[2 * kDigitsWritten] = {};  // n's 24 digits right-aligned in the first half
  if (n < 100000000) {
    write_eight(buf + 16, static_cast<std::uint32_t>(n));
  } else {
    const std::uint64_t high = n / 100000000;
    write_eight(buf + 16, static_cast<std::uint32_t>(n - high * 100000000));
    if (high < 100000000) {
      write_eight(buf + 8, static_cast<std::uint32_t>(high));
    } else {  // 17 digits: the first alone
      const auto first = static_cast<std::uint32_t>(high / 100000000);
      write_eight(buf + 8, static_cast<std::uint32_t>(high - first * std::uint64_t{100000000}));
      buf[7] = static_cast<char>('0' + first);
    }
  }
  std::memcpy(p, buf + kDigitsWritten - size, kDigitsWritten);
}

// v as fmt::format("{}", v) writes it, at p; returns the end. Its fixed-size copies write past the
// end, up to kCellRoom characters from p in all: the caller's room must hold them.
// Finite v: the shortest digits that round-trip (Dragonbox, fmt's own), placed as fmt places
// them: exponent form d[.ddd]e±XX when the decimal exponent is < -4 or >= 16, else fixed.
// Written here because fmt's general writer costs twice the digits' search (a trace cell each).
constexpr std::size_t kMaxCell = 32;    // the longest cell, -2.2250738585072014e-308, is 24
constexpr std::size_t kCellRoom = 34;   // the sign, 16 digits and the fraction's 16-byte move past the point
char* write_number(char* p, double v) {
  if (!std::isfinite(v)) return fmt::format_to(p, FMT_COMPILE("{}"), v);
  const double magnitude = std::abs(v);
  if (std::signbit(v)) *p = '-';
  // Whole numbers (iteration, counters) without a fraction, as their integer: |v| < 1e15, so the
  // truncation is exact and v is whole exactly when it equals it. -0 is written "0".
  if (magnitude < 1e15 && static_cast<double>(static_cast<std::int64_t>(magnitude)) == magnitude) {
    const auto n = static_cast<std::uint64_t>(magnitude);
    p += n != 0 && std::signbit(v);
    const int size = fmt::detail::count_digits(n);
    write_digits(p, n, size);
    return p + size;
  }
  p += std::signbit(v);
  const auto dec = fmt::detail::dragonbox::to_decimal(magnitude);
  const int size = fmt::detail::count_digits(dec.significand);
  const int output_exp = dec.exponent + size - 1;
  if (output_exp < -4 || output_exp >= 16) {
    // d.ddd: the digits one place on, the first moved back before the point.
    write_digits(p + 1, dec.significand, size);
    p[0] = p[1];
    if (size > 1) {
      p[1] = '.';
      p += size + 1;
    } else {
      p += 1;
    }
    *p++ = 'e';
    *p++ = output_exp < 0 ? '-' : '+';
    const auto e = static_cast<std::uint32_t>(output_exp < 0 ? -output_exp : output_exp);
    const int digits = e >= 100 ? 3 : 2;  // at least two, as fmt
    std::memcpy(p, kQuads.digits + 4 * e + 4 - digits, 4);
    return p + digits;
  }
  const int point = dec.exponent + size;  // digits before the decimal point: -3 … 16
  if (dec.exponent >= 0) {                // ≥ 1e15, whole
    write_digits(p, dec.significand, size);
    std::memset(p + size, '0', static_cast<std::size_t>(dec.exponent));
    return p + point;
  }
  if (point > 0) {
    // The digits, then the fraction's (at most 16, as size ≤ 17) moved one place on for the point.
    write_digits(p, dec.significand, size);
    char fraction[16];
    std::memcpy(fraction, p + point, sizeof fraction);
    p[point] = '.';
    std::memcpy(p + point + 1, fraction, sizeof fraction);
    return p + size + 1;
  }
  // 0.000ddd: "0." and -point zeros (at most 3) before the digits.
  std::memcpy(p, "0.000000", 8);
  write_digits(p + 2 - point, dec.significand, size);
  return p + 2 - point + size;
}

}  // namespace

std::string to_csv(const Table& table) {
  std::string out;
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    if (c) out += ',';
    out += table.columns[c];
  }
  out += '\n';
  const std::size_t n = table.columns.size();
  out.reserve(out.size() + table.values.size() * 20);  // a trace's cells: ≈ 18 characters
  // One row at a time into a scratch row with room for every cell at its longest and a cell's
  // overshoot, then appended: the text is copied once, a row at a time.
  std::vector<char> scratch(n * (kMaxCell + 1) + kCellRoom + 1);
  for (std::size_t r = 0; r < table.rows(); ++r) {
    char* const row = scratch.data();
    char* p = row;
    const double* values = table.values.data() + r * n;
    for (std::size_t c = 0; c < n; ++c) {
      if (c) *p++ = ',';
      p = write_number(p, values[c]);
    }
    *p++ = '\n';
    out.append(row, static_cast<std::size_t>(p - row));
  }
  return out;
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
