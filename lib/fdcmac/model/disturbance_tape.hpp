// The values a random source computes or draws, recorded in order on a RandomTape and shared
// between the runs of one process: a random disturbance's evaluations, a sensor noise's normals.
// A random torque (model/disturbance.hpp) is a function of the times it is asked, in order: its
// phasors start fresh, and each evaluation depends only on them and the time. The runs of a sweep that share a
// realisation (the same seed, bandwidth, components and joints: every controller and deviation
// of one replicate, common random numbers) ask the same times, so the unscaled sums Σ_k sin θ_jk
// one run computed are the sums the next would compute, bit for bit. The first run of a torque
// records them; when its disturbance is destroyed the tape is published, and a later torque of
// the same key replays it while it asks the recorded times, then computes on (after computing
// the tape's times itself, so its phasors are what they would have been).
// The sensor noise's normals are shared the same way (SharedNormals, model/gaussian_noise.hpp):
// a tape of them has no times, only the normals in order.
// At most kKeptTapes tapes are kept (the oldest published goes): experiment/batch.hpp runs the
// jobs of one realisation one after another so that each tape is used while kept.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace fdcmac {

struct RandomTape {
  std::vector<double> t;       // a random torque's evaluation times, in order (a tape of normals: none)
  std::vector<double> values;  // in order: per evaluation one unscaled sum per joint, or the normals drawn
};

// The realisation of a random torque: what its unscaled sums depend on.
std::string disturbance_tape_key(std::uint64_t seed, double bandwidth, int components, int joints);
// The normals of GaussianNoise(seed).
std::string normals_tape_key(std::uint64_t seed);

constexpr int kKeptTapes = 4;

// What a new random torque of `key` does: replay a published tape, record one (it is the first,
// or the tape of the first was dropped), or neither (another torque of the key is recording).
struct RandomTapeUse {
  std::shared_ptr<const RandomTape> replay;
  std::shared_ptr<RandomTape> record;
};
RandomTapeUse use_random_tape(const std::string& key);
// The recording ends: an empty tape gives the key back to the next torque; a tape longer than
// the kept one replaces it.
void publish_random_tape(const std::string& key, std::shared_ptr<RandomTape> tape);

// A recording tape, published when its owner is destroyed or assigned; a copy records nothing.
struct TapeRecorder {
  std::string key;
  std::shared_ptr<RandomTape> tape;
  TapeRecorder() = default;
  TapeRecorder(const TapeRecorder& /*other*/) {}
  TapeRecorder& operator=(const TapeRecorder& /*other*/) {
    if (tape) publish_random_tape(key, std::move(tape));
    return *this;
  }
  ~TapeRecorder() {
    if (tape) publish_random_tape(key, std::move(tape));
  }
};

}  // namespace fdcmac
