// Where the tests find the source tree, their data and the fdcmac program. The values are built
// into one generated translation unit (tests/CMakeLists.txt), not passed as -D defines: a define
// with an absolute path made every test file's compile differ between two clones, so a clone in
// another folder missed the compiler cache on all of them.
#pragma once

#include <string>

namespace fdcmac::test {

// The source tree's root, or `rel` below it ("configs/robots" → "<root>/configs/robots").
std::string source_path(const std::string& rel = "");
// tests/data, or `rel` below it (the reference values and other inputs the tests read).
std::string data_path(const std::string& rel = "");
// The fdcmac program built beside the tests.
const std::string& cli_path();

}  // namespace fdcmac::test
