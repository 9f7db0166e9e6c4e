// The arm of Table 4.2 (ArmParams' defaults), shared by the tests that run on it: one definition,
// so test files that define nothing else alike can share a unity translation unit.
#pragma once

#include "fdcmac/model/arm.hpp"

namespace fdcmac::test {

inline const ArmParams kArm{};  // Table 4.2

}  // namespace fdcmac::test
