#include "fdcmac/model/trig_memo.hpp"

#include <cmath>
#include <limits>

#include <catch2/catch.hpp>

using namespace fdcmac;

TEST_CASE("trig memo: the same bits as std::sin and std::cos, repeated or not", "[arm][trig]") {
  for (double x : {0.3, 0.3, -1.25, 2.0, 2.0, 1e-300, -3.14159, 1e6}) {
    const SinCos t = sincos_memo(x);
    CHECK(t.sin == std::sin(x));
    CHECK(t.cos == std::cos(x));
  }
}

TEST_CASE("trig memo: arguments equal as numbers but not as bits are told apart", "[arm][trig]") {
  sincos_memo(0.0);
  const SinCos neg = sincos_memo(-0.0);  // sin(−0) = −0
  CHECK(neg.sin == 0.0);
  CHECK(std::signbit(neg.sin));
  const SinCos nan = sincos_memo(std::numeric_limits<double>::quiet_NaN());
  CHECK(std::isnan(nan.sin));
  CHECK(std::isnan(nan.cos));
  CHECK(sincos_memo(0.5).cos == std::cos(0.5));  // a NaN before does not stick
}
