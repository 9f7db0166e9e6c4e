// The generated parts of docs/config.md: the key tables of every section (top level, arm,
// model, task, plant options, sim, each registered controller, a CMAC network, output) and the
// limits, rendered from the same declarations that read and write the config. In the file each
// sits between the lines
//   <!-- generated: NAME (from the key declarations; FDCMAC_WRITE_DOCS=1 to rewrite) -->
//   <!-- end generated: NAME -->
// and tests/unit/experiment/config_docs_test.cpp fails when one differs from what the declarations give.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace fdcmac {

// `text` (docs/config.md) with every generated block replaced by its current rendering.
// Throws std::invalid_argument when a block's markers are missing or out of order.
std::string render_config_docs(const std::string& text);

}  // namespace fdcmac
