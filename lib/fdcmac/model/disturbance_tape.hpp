// The random disturbance's evaluations shared between the runs of one process. A random torque
// (model/disturbance.hpp) is a function of the times it is asked, in order: its phasors start
// fresh, and each evaluation depends only on them and the time. The runs of a sweep that share a
// realisation (the same seed, bandwidth, components and joints: every controller and deviation
// of one replicate, common random numbers) ask the same times, so the unscaled sums Σ_k sin θ_jk
// one run computed are the sums the next would compute, bit for bit. The first run of a torque
// records them; when its disturbance is destroyed the tape is published, and a later torque of
// the same key replays it while it asks the recorded times, then computes on (after computing
// the tape's times itself, so its phasors are what they would have been).
// At most kKeptTapes tapes are kept (the oldest published goes): experiment/batch.hpp runs the
// jobs of one torque one after another so that each tape is used while kept.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace fdcmac {

struct DisturbanceTape {
  std::vector<double> t;     // the evaluation times, in order
  std::vector<double> sums;  // per evaluation, one unscaled sum per joint
};

// The realisation of a random torque: what its unscaled sums depend on.
std::string disturbance_tape_key(std::uint64_t seed, double bandwidth, int components, int joints);

constexpr int kKeptTapes = 4;

// What a new random torque of `key` does: replay a published tape, record one (it is the first,
// or the tape of the first was dropped), or neither (another torque of the key is recording).
struct DisturbanceTapeUse {
  std::shared_ptr<const DisturbanceTape> replay;
  std::shared_ptr<DisturbanceTape> record;
};
DisturbanceTapeUse use_disturbance_tape(const std::string& key);
// The recording ends: an empty tape gives the key back to the next torque; a tape longer than
// the kept one replaces it.
void publish_disturbance_tape(const std::string& key, std::shared_ptr<DisturbanceTape> tape);

}  // namespace fdcmac
