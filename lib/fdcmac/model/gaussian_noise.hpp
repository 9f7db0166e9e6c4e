// A seeded source of standard normal and uniform numbers that gives the same sequence on every
// platform: std::mt19937_64 is fully specified by the standard, the std:: distributions are not,
// so the transforms are written out here (Box–Muller, 53-bit uniforms).
#pragma once

#include <cstdint>
#include <random>

namespace fdcmac {

class GaussianNoise {
 public:
  explicit GaussianNoise(std::uint64_t seed) : engine_(seed) {}

  // Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

  // Standard normal (mean 0, variance 1).
  double normal();

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace fdcmac
