// sin x and cos x, remembered (per thread) for the next call with the same argument, bit for
// bit. In one plant step the elbow angle q2 of the current state is evaluated three times — by
// the controller's model (g, or the computed torque), by the recorder's true model and by the
// first RK4 stage — and one sincos now serves all three (about 15 ns each). The values are
// those of std::sin and std::cos, a pure function of the argument, so no result changes.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstring>

namespace fdcmac {

struct SinCos {
  double sin = 0.0, cos = 1.0;
};

inline SinCos sincos_memo(double x) {
  struct Memo {
    std::uint64_t bits = 0;
    bool valid = false;
    SinCos value;
  };
  thread_local Memo memo;
  std::uint64_t bits;
  std::memcpy(&bits, &x, sizeof bits);
  if (!memo.valid || bits != memo.bits) {
    memo.value.sin = std::sin(x);  // with the cos below: one sincos call
    memo.value.cos = std::cos(x);
    memo.bits = bits;
    memo.valid = true;
  }
  return memo.value;
}

}  // namespace fdcmac
