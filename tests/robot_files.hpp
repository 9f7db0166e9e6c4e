// The shipped robot descriptions (configs/robots/), for the tests of the n-joint arms.
#pragma once

#include <string>

namespace fdcmac::test {

inline std::string robot(const std::string& name) { return std::string(FDCMAC_SOURCE_DIR) + "/configs/robots/" + name; }

}  // namespace fdcmac::test
