// Minimum-jerk rest-to-rest profile (Flash & Hogan 1985): the quintic on τ ∈ [0, 1]
//   s(τ)     = 10τ³ − 15τ⁴ + 6τ⁵
//   ds/dτ    = 30τ² − 60τ³ + 30τ⁴      = 30 τ² (1 − τ)²
//   d²s/dτ²  = 60τ − 180τ² + 120τ³     = 60 τ (1 − τ)(1 − 2τ)
// with s(0) = 0, s(1) = 1 and zero first and second derivatives at both ends, so pieces joined
// end to end are C². Outside [0, 1] it is clamped: s = 0 before, 1 after, derivatives 0.
// For a move of duration T, scale ds by 1/T and dds by 1/T².
#pragma once

#include "fdcmac/task/scalar_reference.hpp"

namespace fdcmac {

// The profile and its τ-derivatives at tau (ds = ds/dτ, dds = d²s/dτ²). A NaN tau gives NaN.
ScalarReference min_jerk(double tau);

}  // namespace fdcmac
