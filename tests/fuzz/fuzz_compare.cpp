// Fuzz target: the readers behind `fdcmac compare` (io/result_compare) for each file kind —
// CSV, JSON, YAML — on arbitrary EXPECTED and ACTUAL files: the input split at its middle,
// each half written as a file of each kind in a private temporary directory. compare_results
// reports unreadable files as differences, so nothing but a ConfigError may escape it; a
// crash, hang, leak or undefined behaviour is a finding.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>

#include <unistd.h>

#include "fdcmac/io/config_error.hpp"
#include "fdcmac/io/result_compare.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path& scratch() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("fdcmac-fuzz-compare-" + std::to_string(::getpid()));
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

void write(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << text;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::string expected = text.substr(0, size / 2);
  const std::string actual = text.substr(size / 2);
  for (const char* name : {"f.csv", "f.json", "f.yaml"}) {
    const fs::path e = scratch() / (std::string("e-") + name);
    const fs::path a = scratch() / (std::string("a-") + name);
    write(e, expected);
    write(a, actual);
    try {
      const fdcmac::CompareReport report = fdcmac::compare_results(e, a);
      (void)fdcmac::format_report(report);
      (void)fdcmac::format_report(fdcmac::compare_results(e, e));
    } catch (const fdcmac::ConfigError&) {
    }
  }
  return 0;
}
