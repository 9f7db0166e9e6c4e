// Timing helpers shared by every fdcmac-bench case: wall-clock stopwatch, median, and a compiler
// barrier that keeps benchmarked results alive. Benchmarks print figures; they never assert.
#pragma once

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <vector>

namespace fdcmac::bench {

using Clock = std::chrono::steady_clock;

inline double elapsed_ns(Clock::time_point from, Clock::time_point to) {
  return std::chrono::duration<double, std::nano>(to - from).count();
}

// Median of a non-empty sample (mean of the two middle values for an even count).
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Tells the optimiser that `value` is used, so the work producing it is not removed.
template <class T>
inline void keep(const T& value) {
  asm volatile("" : : "r,m"(value) : "memory");
}

}  // namespace fdcmac::bench
