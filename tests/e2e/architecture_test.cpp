// docs/architecture.md's one promise about the tree: lib/fdcmac/ is grouped in folders that
// form a stack (data flows upwards), and no file includes a folder above its own. The layer
// order here is the one drawn in docs/architecture.md; a new folder must be placed in both.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>
#include "test_paths.hpp"

namespace fs = std::filesystem;

namespace {

// Bottom to top. `cmac` needs nothing of the arm: it sits beside model/task, below control.
const std::vector<std::string> kLayers{"io", "model", "task", "cmac", "control", "sim", "experiment"};

int layer_of(const std::string& folder) {
  const auto it = std::find(kLayers.begin(), kLayers.end(), folder);
  return it == kLayers.end() ? -1 : static_cast<int>(it - kLayers.begin());
}

}  // namespace

TEST_CASE("architecture: every library file lives in a known folder and includes none above it", "[architecture]") {
  const fs::path lib = fs::path(fdcmac::test::source_path()) / "lib" / "fdcmac";
  const std::regex include_re(R"re(#include\s+"fdcmac/([a-z_]+)/)re");
  std::size_t files = 0, includes = 0;
  for (const auto& e : fs::recursive_directory_iterator(lib)) {
    if (!e.is_regular_file()) continue;
    const fs::path rel = fs::relative(e.path(), lib);
    CAPTURE(rel.string());
    // One level of folders: lib/fdcmac/<folder>/<file>.
    REQUIRE(std::distance(rel.begin(), rel.end()) == 2);
    const std::string folder = rel.begin()->string();
    const int own = layer_of(folder);
    REQUIRE(own >= 0);
    ++files;
    std::ifstream in(e.path());
    std::string line;
    while (std::getline(in, line)) {
      std::smatch m;
      if (!std::regex_search(line, m, include_re)) continue;
      ++includes;
      CAPTURE(line);
      const int other = layer_of(m[1].str());
      REQUIRE(other >= 0);
      CHECK(other <= own);
    }
  }
  CHECK(files >= 60);
  CHECK(includes >= 60);
}

TEST_CASE("architecture: the layer order in docs/architecture.md is the one this test enforces", "[architecture]") {
  std::ifstream in(fs::path(fdcmac::test::source_path()) / "docs" / "architecture.md");
  REQUIRE(in);
  std::stringstream text;
  text << in.rdbuf();
  std::string order;
  for (auto it = kLayers.rbegin(); it != kLayers.rend(); ++it) order += (order.empty() ? "" : " → ") + *it + "/";
  CAPTURE(order);
  // The stack is written top to bottom on one line in the doc.
  CHECK(text.str().find(order) != std::string::npos);
}

TEST_CASE("architecture: test files live under tests/unit/<library folder>/ or tests/e2e/, and no test name holds a semicolon",
          "[architecture]") {
  // tests/CMakeLists.txt compiles tests/unit/*/ and tests/e2e/ only: a test file elsewhere would
  // never build. ctest registers each Catch2 test by name and splits a name at ';' into entries that
  // match nothing, so such a test would silently never run in CI.
  const fs::path tests = fs::path(fdcmac::test::source_path()) / "tests";
  const std::regex name_re(R"re(TEST_CASE\s*\(\s*"([^"]*)")re");
  std::size_t files = 0, names = 0;
  for (const auto& e : fs::recursive_directory_iterator(tests)) {
    const std::string file = e.path().filename().string();
    if (!e.is_regular_file() || file.size() < 9 || file.compare(file.size() - 9, 9, "_test.cpp") != 0) continue;
    const fs::path rel = fs::relative(e.path(), tests);
    CAPTURE(rel.string());
    const std::string top = rel.begin()->string();
    if (top == "fuzz" || top == "slurm") continue;  // their own targets and scripts
    const bool in_unit = top == "unit" && std::distance(rel.begin(), rel.end()) == 3 && layer_of(std::next(rel.begin())->string()) >= 0;
    const bool in_e2e = top == "e2e" && std::distance(rel.begin(), rel.end()) == 2;
    CHECK((in_unit || in_e2e));
    ++files;
    std::ifstream in(e.path());
    std::stringstream text;
    text << in.rdbuf();
    const std::string body = text.str();
    for (std::sregex_iterator it(body.begin(), body.end(), name_re), end; it != end; ++it) {
      CAPTURE((*it)[1].str());
      CHECK((*it)[1].str().find(';') == std::string::npos);
      ++names;
    }
  }
  CHECK(files > 80);
  CHECK(names > 400);
}
