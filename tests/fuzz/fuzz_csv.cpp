// Fuzz target: the readers of result files (io/csv.hpp parse_csv_rows and parse_number, used by
// compare, merge and --resume; io/json.hpp parse_json) on arbitrary text. Their documented
// failure, std::runtime_error (an unterminated quote, a ragged row, malformed or too deep JSON),
// is accepted; a crash, hang, leak or undefined behaviour is a finding. What parse_json reads
// back must also write and read again to the same value.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "fdcmac/io/csv.hpp"
#include "fdcmac/io/json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const fdcmac::CsvRows table = fdcmac::parse_csv_rows(text);
    for (const auto& row : table.rows) {
      for (const auto& cell : row) {
        double value = 0.0;
        (void)fdcmac::parse_number(cell, value);
      }
    }
  } catch (const std::runtime_error&) {
  }
  try {
    const fdcmac::Json value = fdcmac::parse_json(text, "fuzz.json");
    if (fdcmac::parse_json(fdcmac::to_json_text(value), "rewritten.json") != value) std::abort();
  } catch (const std::runtime_error&) {
  }
  return 0;
}
