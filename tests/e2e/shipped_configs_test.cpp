// Every experiment file shipped under configs/ parses and validates — a sweep in every one of
// its runs — so a config a user copies from the repository never fails on a key we renamed.
#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "fdcmac/experiment/experiment_config.hpp"
#include "fdcmac/experiment/sweep.hpp"
#include "test_paths.hpp"

namespace fs = std::filesystem;

TEST_CASE("shipped configs: every file under configs/ is a valid experiment or sweep", "[config][slow]") {
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(fs::path(fdcmac::test::source_path()) / "configs")) {
    if (e.is_regular_file() && e.path().extension() == ".yaml") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  CHECK(files.size() >= 20);  // thesis, explain, beyond, examples, studies
  for (const auto& f : files) {
    CAPTURE(f.string());
    std::size_t runs = 0;
    REQUIRE_NOTHROW([&] {
      const std::optional<fdcmac::Sweep> sweep = fdcmac::load_sweep(f.string());
      runs = sweep ? sweep->runs.size() : (fdcmac::load_experiment(f.string()), 1);
    }());
    CHECK(runs >= 1);
  }
}
