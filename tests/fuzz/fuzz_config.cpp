// Fuzz target: the config reader (io/yaml_reader) and the experiment and sweep parsers behind
// it, on arbitrary text. The only accepted failure is a ConfigError (bad input, reported with
// its place); anything else that escapes — another exception, a crash, a hang (> 1 s, libFuzzer
// -timeout=1), a leak or undefined behaviour — is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fdcmac/experiment/sweep.hpp"
#include "fdcmac/io/config_error.hpp"

namespace {

// Planning a large sweep is linear but not instant (docs/reliability.md); the fuzzer checks the
// first runs of one, as their validation is the same code for every run.
struct EnoughRuns {};
constexpr std::size_t kRunsChecked = 256;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto on_run = [](std::size_t done, std::size_t) {
      if (done >= kRunsChecked) throw EnoughRuns{};
    };
    (void)fdcmac::load_sweep_from_string(text, "fuzz.yaml", "fuzz", {}, on_run);
    (void)fdcmac::load_sweep_from_string(text, "fuzz.yaml", "fuzz", {"controller.gain=2"}, on_run);
  } catch (const fdcmac::ConfigError&) {
  } catch (const EnoughRuns&) {
  }
  return 0;
}
