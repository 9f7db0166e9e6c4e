// Fuzz target: the CSV reader of `fdcmac compare` (io/result_compare.hpp parse_csv and
// parse_number) on arbitrary text. Its documented failure, std::runtime_error for an
// unterminated quote, is accepted; a crash, hang, leak or undefined behaviour is a finding.
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include "fdcmac/io/result_compare.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    for (const auto& row : fdcmac::parse_csv(text)) {
      for (const auto& cell : row) {
        double value = 0.0;
        (void)fdcmac::parse_number(cell, value);
      }
    }
  } catch (const std::runtime_error&) {
  }
  return 0;
}
