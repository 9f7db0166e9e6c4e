#include "fdcmac/model/gaussian_noise.hpp"

#include <cmath>
#include <utility>

#include "fdcmac/model/fast_sincos.hpp"
#include "fdcmac/model/types.hpp"

namespace fdcmac {

// Flattened: the engine's draw and fast_sincos inline here (out of line, the two draws' calls
// cost what fast_sincos saves).
[[gnu::flatten]] double GaussianNoise::normal() {
  if (has_spare_) {
    has_spare_ = false;
    return spare_;
  }
  // Box–Muller: u1 ∈ (0, 1] so the log is finite. sin a and cos a by fast_sincos (within 2 ulp
  // of libm's for a ∈ [0, 2π), a third of its instructions; the sensor noise draws a pair a
  // joint each control step).
  const double u1 = 1.0 - uniform();
  const double u2 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  const SinCos a = fast_sincos(2.0 * kPi * u2);
  spare_ = r * a.sin;
  has_spare_ = true;
  return r * a.cos;
}

SharedNormals::SharedNormals(std::uint64_t seed, bool shared) : noise_(seed) {
  if (!shared) return;
  recorder_.key = normals_tape_key(seed);
  RandomTapeUse use = use_random_tape(recorder_.key);
  replay_ = std::move(use.replay);
  recorder_.tape = std::move(use.record);
  if (replay_) {
    replayed_ = replay_->values.data();
    replay_size_ = replay_->values.size();
  }
}

double SharedNormals::draw() {
  if (replay_) {
    for (std::size_t i = 0; i < cursor_; ++i) noise_.normal();
    replay_.reset();
    replayed_ = nullptr;
    replay_size_ = 0;
  }
  const double v = noise_.normal();
  if (recorder_.tape) recorder_.tape->values.push_back(v);
  return v;
}

}  // namespace fdcmac
