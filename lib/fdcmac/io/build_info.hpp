// How this program was built, for provenance.json (experiment/provenance.hpp). Defined in a file
// that lib/build_info.cmake generates on every build: the git revision and dirty state of the
// source tree at build time ("unknown" without git), and the compiler, build type and flags.
#pragma once

namespace fdcmac {

struct BuildInfo {
  const char* revision;    // full commit hash, or "unknown"
  const char* dirty;       // "true": tracked files had uncommitted changes; "false"; "unknown"
  const char* compiler;    // e.g. "GNU 12.2.0"
  const char* build_type;  // e.g. "Release"
  const char* flags;       // CMAKE_CXX_FLAGS and those of the build type (and sanitizer flags)
};

const BuildInfo& build_info();

}  // namespace fdcmac
