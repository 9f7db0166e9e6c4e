// Fuzz target: the config reader (io/yaml_reader) and the experiment and sweep parsers behind
// it, on arbitrary text. The only accepted failure is a ConfigError (bad input, reported with
// its place); anything else that escapes — another exception, a crash, a hang (> 1 s, libFuzzer
// -timeout=1), a leak or undefined behaviour — is a finding.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "fdcmac/experiment/sweep.hpp"
#include "fdcmac/io/config_error.hpp"

namespace {

// Planning a large sweep is linear but not instant (docs/reliability.md: ~6 ms a run under
// ASan); the fuzzer checks the first runs of one, as their validation is the same code for
// every run, and stays well inside libFuzzer's 1 s (wall clock) on a loaded machine.
struct EnoughRuns {};
constexpr std::size_t kRunsChecked = 16;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto on_run = [](std::size_t done, std::size_t) {
      if (done >= kRunsChecked) throw EnoughRuns{};
    };
    // Half the inputs with a --set on top, where overrides meet the file's keys and sweeps.
    const std::vector<std::string> overrides = size % 2 ? std::vector<std::string>{"controller.gain=2"}
                                                        : std::vector<std::string>{};
    (void)fdcmac::load_sweep_from_string(text, "fuzz.yaml", "fuzz", overrides, on_run);
  } catch (const fdcmac::ConfigError&) {
  } catch (const EnoughRuns&) {
  }
  return 0;
}
