// docs/config.md's key tables are generated from the key declarations (config_docs.hpp); this
// test fails when the file and the declarations differ. FDCMAC_WRITE_DOCS=1 rewrites the file.
#include "fdcmac/experiment/config_docs.hpp"

#include <cstdlib>
#include <set>

#include <catch2/catch.hpp>

#include "fdcmac/control/controller_registry.hpp"
#include "fdcmac/experiment/experiment_config.hpp"
#include "test_util.hpp"
#include "test_paths.hpp"

using namespace fdcmac;
using Catch::Matchers::Contains;

TEST_CASE("config docs: docs/config.md's key tables match the declarations", "[config][docs]") {
  const std::string path = fdcmac::test::source_path() + "/docs/config.md";
  const std::string text = test::read_text(path);
  const std::string rendered = render_config_docs(text);
  const char* write = std::getenv("FDCMAC_WRITE_DOCS");
  if (write != nullptr && std::string(write) == "1") {
    test::write_text(path, rendered);
    WARN("rewrote " << path);
    return;
  }
  CHECK(rendered == text);
}

TEST_CASE("config docs: every declared controller key has a row, and every row's key reads", "[config][docs]") {
  const std::string text = render_config_docs(test::read_text(fdcmac::test::source_path() + "/docs/config.md"));
  for (const auto& e : controller_registry()) {
    CAPTURE(e.name);
    CHECK_THAT(text, Contains("### `controller.type: " + e.name + "`"));
    for (const auto& row : e.docs()) {
      CAPTURE(row.key);
      CHECK_THAT(text, Contains("| `" + row.key + "` |"));
    }
  }
  for (const auto& row : plant_section().docs("plant.", PlantConfig{})) CHECK_THAT(text, Contains("| `" + row.key + "` |"));
}

TEST_CASE("config docs: a missing marker is an error, not a silent skip", "[config][docs]") {
  CHECK_THROWS_AS(render_config_docs("# nothing generated here\n"), std::invalid_argument);
}
