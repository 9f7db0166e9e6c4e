// The CMAC's address hash (thesis ch. 3.5): lattice-cell key → table row.
//
// A lattice cell is identified exactly by its mixed-radix key (see Cmac, docs/cmac.md):
//   key = l·Π_i(r_i + 1) + Σ_i k_i·Π_{j<i}(r_j + 1),   k_i ∈ [0, r_i], l ∈ [0, Q)
// The row of a hashed table of N rows is
//   row = ⌊ mix(key) · N / 2⁶⁴ ⌋
// where mix is MurmurHash3's 64-bit finaliser (fmix64, a bijection of 64-bit words with full
// avalanche) and the reduction is Lemire's multiply-high "fastrange" (uniform for any N, no
// division, uses the well-mixed high bits). Deterministic: no seed, no platform dependence.
//
// Why a full mixer and not a linear multiplicative hash: keys of neighbouring cells differ by
// fixed strides, and a linear hash (key·A) maps translated pairs of cells onto translated pairs
// of rows, so one collision comes with a whole family of correlated collisions (two regions of
// the input space sharing a layer). A bijective mixer makes collisions independent events.
#pragma once

#include <cstdint>

namespace fdcmac {

// MurmurHash3 fmix64 (Austin Appleby, public domain): bijective, every input bit affects every
// output bit with probability ≈ 1/2.
constexpr std::uint64_t cmac_mix(std::uint64_t key) {
  key ^= key >> 33;
  key *= 0xff51afd7ed558ccdULL;
  key ^= key >> 33;
  key *= 0xc4ceb9fe1a85ec53ULL;
  key ^= key >> 33;
  return key;
}

// ⌊h·n / 2⁶⁴⌋ ∈ [0, n): the high half of the 128-bit product (n ≤ 2³²·… any 64-bit n).
inline std::uint64_t cmac_reduce(std::uint64_t h, std::uint64_t n) {
  __extension__ using u128 = unsigned __int128;  // GCC/Clang; __extension__ silences -Wpedantic
  return static_cast<std::uint64_t>((static_cast<u128>(h) * n) >> 64);
}

// The row that lattice cell `key` occupies in a hashed table of `rows` rows.
inline std::uint64_t cmac_hashed_row(std::uint64_t key, std::uint64_t rows) {
  return cmac_reduce(cmac_mix(key), rows);
}

}  // namespace fdcmac
