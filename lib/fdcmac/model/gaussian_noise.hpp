// A seeded source of standard normal and uniform numbers that gives the same sequence on every
// platform: std::mt19937_64 is fully specified by the standard, the std:: distributions are not,
// so the transforms are written out here (Box–Muller, 53-bit uniforms).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <random>

#include "fdcmac/model/disturbance_tape.hpp"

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

// GaussianNoise(seed)'s normals, shared between the runs of one process that draw from one seed
// (the sensor noise of every controller and noise level of one replicate: common random numbers,
// docs/seeds.md). The first source of a seed records the normals it draws, published when it is
// destroyed (model/disturbance_tape.hpp, key normals_tape_key); a later one returns the recorded
// normals, and past the tape's end draws on from its own generator after drawing the tape's
// normals itself. So every source returns GaussianNoise(seed)'s normals in order, bit for bit.
class SharedNormals {
 public:
  // shared = false: a plain GaussianNoise(seed), no tape looked up or recorded.
  SharedNormals(std::uint64_t seed, bool shared);

  double normal() { return cursor_ < replay_size_ ? replayed_[cursor_++] : draw(); }

 private:
  double draw();  // leaves the tape if there is one, then draws (and records)

  GaussianNoise noise_;
  std::shared_ptr<const RandomTape> replay_;
  const double* replayed_ = nullptr;
  std::size_t replay_size_ = 0;
  std::size_t cursor_ = 0;  // normals returned from the tape
  TapeRecorder recorder_;
};

}  // namespace fdcmac
