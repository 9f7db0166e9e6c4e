// Seed streams (issue 14): every random source of a run draws from its own seed, derived from
// the config's top-level `seed`, the run's `replicate` index and the source's name — never from
// a worker, thread, shard or the other runs of a sweep — so a run's numbers depend on its config
// alone. The derivation is splitmix64 (Steele, Lea & Flood 2014; Vigna's reference code) used as
// a mixing function, fed the seed, the replicate and then the name's bytes one at a time:
//   h₀ = mix(seed), h₁ = mix(h₀ ⊕ replicate), hₖ₊₁ = mix(hₖ ⊕ byteₖ), stream = h_last >> 2
// where mix(x) = the splitmix64 output for the state x (x + 0x9e3779b97f4a7c15, then the two
// xor-shift-multiply rounds and a final xor-shift). The >> 2 keeps the result within the
// per-source seed keys' range 0 … 2^62, so a resolved config can write the seed it used.
// Deriving from the replicate index and not from the run's other parameters is deliberate: every
// controller and every swept value of a sweep point sees the same realisation for the same
// replicate (common random numbers), which is what makes paired comparisons over seeds valid.
#pragma once

#include <cstdint>
#include <string_view>

namespace fdcmac {

// One splitmix64 step: the output for the generator state `state` (before its increment).
constexpr std::uint64_t splitmix64(std::uint64_t state) {
  std::uint64_t z = state + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The seed of the random source `source` (e.g. "plant.disturbance") of replicate `replicate`
// of a config whose top-level seed is `seed`; in [0, 2^62).
constexpr std::uint64_t seed_stream(std::uint64_t seed, std::uint64_t replicate, std::string_view source) {
  std::uint64_t h = splitmix64(splitmix64(seed) ^ replicate);
  for (char ch : source) h = splitmix64(h ^ static_cast<unsigned char>(ch));
  return h >> 2;
}

}  // namespace fdcmac
