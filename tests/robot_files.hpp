// The shipped robot descriptions (configs/robots/), for the tests of the n-joint arms.
#pragma once

#include <string>
#include "test_paths.hpp"

namespace fdcmac::test {

inline std::string robot(const std::string& name) { return fdcmac::test::source_path() + "/configs/robots/" + name; }

}  // namespace fdcmac::test
