// FDCMAC_TARGET_CLONES: on x86-64 Linux a hot loop marked with it is compiled twice, for AVX2 and
// for the SSE2 baseline, and the loader picks one for the CPU (ifunc). "avx2" does not imply FMA,
// so both clones execute the same IEEE operations in the same order (elementwise, no contraction,
// no reassociation) and their results are bit-identical whichever runs.
#pragma once

// Not with clang (the sanitizer and fuzz tree): clang 14 emits a clone's resolver only in a
// translation unit that calls it, so a cloned function called from another one (Cmac::activate)
// would be an undefined symbol there.
#if defined(__x86_64__) && defined(__linux__) && !defined(__AVX2__) && !defined(__clang__) && defined(__has_attribute)
#if __has_attribute(target_clones)
#define FDCMAC_TARGET_CLONES __attribute__((target_clones("avx2", "default")))
#endif
#endif
#ifndef FDCMAC_TARGET_CLONES
#define FDCMAC_TARGET_CLONES
#endif
