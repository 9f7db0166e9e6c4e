cmake_minimum_required(VERSION 3.16)
project(fdcmac VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(FDCMAC_BUILD_TESTS "Build the Catch2 unit tests" ON)
option(FDCMAC_BUILD_BENCH "Build the benchmark executables" ON)
option(FDCMAC_SANITIZE "Instrument everything with AddressSanitizer and UBSan" OFF)
# Precompiled headers (Eigen, fmt, yaml-cpp, Catch2, the standard library) cut a from-scratch
# build by about half: every translation unit otherwise re-parses them.
option(FDCMAC_PCH "Precompile the third-party headers every target includes" ON)
# Unity build of the library (lib/CMakeLists.txt), the test executable (tests/CMakeLists.txt), the
# program and the benchmarks (app/CMakeLists.txt): their files compile several to a translation
# unit, so the templates every file uses (Eigen, fmt, yaml-cpp, Catch2's assertions, CLI11's
# header-only code) are compiled once per batch, not once per file. Off, each file compiles alone
# (quicker rebuilds of one edited file).
option(FDCMAC_UNITY "Compile the library, test, program and benchmark files in batches (unity build)" ON)
include(cmake/unity.cmake)
option(FDCMAC_FUZZ "Build the libFuzzer targets of tests/fuzz (clang; scripts/fuzz)" OFF)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
# Header-only Boost.Math: Student t quantiles of the sweep summary (experiment/sample_statistics.cpp).
find_package(Boost 1.74 REQUIRED)

# n-joint arms from robot descriptions (issue 15): Orocos KDL for the dynamics, urdfdom for the
# URDF parser (docs/architecture.md says why not kdl_parser). Found by header and library: the
# Debian CMake packages add nothing we need.
find_path(FDCMAC_KDL_INCLUDE_DIR kdl/chaindynparam.hpp)
find_library(FDCMAC_KDL_LIBRARY orocos-kdl)
find_path(FDCMAC_URDFDOM_INCLUDE_DIR urdf_parser/urdf_parser.h)
find_library(FDCMAC_URDFDOM_LIBRARY urdfdom_model)
find_library(FDCMAC_CONSOLE_BRIDGE_LIBRARY console_bridge)
foreach(found FDCMAC_KDL_INCLUDE_DIR FDCMAC_KDL_LIBRARY FDCMAC_URDFDOM_INCLUDE_DIR FDCMAC_URDFDOM_LIBRARY
              FDCMAC_CONSOLE_BRIDGE_LIBRARY)
  if(NOT ${found})
    message(FATAL_ERROR "fdcmac: ${found} not found: install the Debian packages liborocos-kdl-dev "
                        "and liburdfdom-dev (scripts/setup installs them)")
  endif()
endforeach()

# lld links in a fraction of GNU ld's time (the test executable: several seconds each build);
# used when installed (scripts/setup installs it), the default linker otherwise. Linking does not
# change the generated code, so results are the same either way.
option(FDCMAC_LLD "Link with lld when it is installed" ON)
find_program(FDCMAC_LD_LLD NAMES ld.lld)
if(FDCMAC_LLD AND FDCMAC_LD_LLD)
  add_link_options(-fuse-ld=lld)
endif()

# __FILE__ relative to the source tree (Catch2 puts it in every assertion): with the absolute path
# a unity batch's test files, included by absolute path, compiled differently in every clone, so
# a clone in another folder missed the compiler cache on all of them (docs/regression.md).
add_compile_options(-fmacro-prefix-map=${PROJECT_SOURCE_DIR}/=)

# Warnings for our own targets only (PRIVATE use), never for consumers.
add_library(fdcmac_warnings INTERFACE)
target_compile_options(fdcmac_warnings INTERFACE -Wall -Wextra -Wpedantic)

# ASan/UBSan everywhere, in a sanitizer tree and in a fuzz tree alike. With clang, four UBSan
# checks stay out of Eigen's functions (tests/sanitizer_ignorelist.txt says which and why): with
# them the sanitized tests ran Eigen's accessors as calls.
if(FDCMAC_SANITIZE OR FDCMAC_FUZZ)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  # Linked as a position-dependent executable: a sanitized test process (one per test case, and
  # the program each end-to-end case starts) spent a fifth of its start-up (0.16 CPU s) applying
  # 660 000 relative relocations of the PIE test executable. Only the link changes (the objects
  # stay as compiled, so their compiler-cache entries do too); the sanitizers work the same.
  add_link_options(-no-pie)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    add_compile_options(-fsanitize-ignorelist=${PROJECT_SOURCE_DIR}/tests/sanitizer_ignorelist.txt)
  endif()
endif()

add_subdirectory(lib)
add_subdirectory(app)
if(FDCMAC_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

if(FDCMAC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
