// Fuzz target: the path-file reader (task/file_path.hpp parse_path_samples, the CSV of
// `task.path: file`) and the spline built on what it accepts, on arbitrary text. Its documented
// failure, std::invalid_argument naming the row and column (a bad header or cell, fewer than
// 3 rows, times not increasing, a last sample not before the lap end), is accepted; a crash,
// hang, leak or undefined behaviour is a finding.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "fdcmac/model/arm.hpp"
#include "fdcmac/task/file_path.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    fdcmac::FilePathParams params;
    params.samples = fdcmac::parse_path_samples(text, "fuzz.csv");
    params.period = params.samples.t.back() + 1.0;
    const fdcmac::FilePath path(params);
    double sum = 0.0;
    for (double f : {0.0, 0.25, 0.5, 0.999}) sum += path.cartesian(f * params.period).p.sum();
    if (sum == 1.2345e300) std::abort();  // keeps the evaluations
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
