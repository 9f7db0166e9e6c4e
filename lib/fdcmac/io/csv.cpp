#include "fdcmac/io/csv.hpp"

#include <cmath>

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
      if (std::isfinite(v) && v == std::floor(v) && std::abs(v) < 1e15) {
        fmt::format_to(std::back_inserter(out), "{}", static_cast<long long>(v));
      } else {
        fmt::format_to(std::back_inserter(out), "{}", v);
      }
    }
    out.push_back('\n');
  }
  return fmt::to_string(out);
}

}  // namespace fdcmac
