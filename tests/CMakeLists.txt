find_package(Catch2 2.13 REQUIRED)
include(Catch)

# One executable. The test files mirror the library: lib/fdcmac/<folder>/<name>.* has its
# tests/unit/<folder>/<name>_test.cpp; tests/e2e/ holds the end-to-end tests (the program run as
# a process, the regression against results/, the shipped configs, the generated docs and reports,
# the plot scripts). Helpers the files share (tests/*.hpp) stay at tests/.
file(GLOB_RECURSE FDCMAC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*_test.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/e2e/*_test.cpp)
list(SORT FDCMAC_TEST_SOURCES)
# The source tree's and the program's paths live in one generated file (tests/test_paths.hpp says
# why): the configure step fills in the source root, the generate step the program's path.
set(FDCMAC_TEST_SOURCE_DIR "${PROJECT_SOURCE_DIR}")
configure_file(test_paths.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/test_paths.cpp.gen @ONLY)
file(GENERATE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/test_paths.cpp INPUT ${CMAKE_CURRENT_BINARY_DIR}/test_paths.cpp.gen)
add_executable(fdcmac_tests main.cpp ${FDCMAC_TEST_SOURCES} ${CMAKE_CURRENT_BINARY_DIR}/test_paths.cpp)
target_include_directories(fdcmac_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fdcmac_tests PRIVATE fdcmac::core Catch2::Catch2 fdcmac_warnings)
set_source_files_properties(${CMAKE_CURRENT_BINARY_DIR}/test_paths.cpp PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON
                            SKIP_PRECOMPILE_HEADERS ON)
# The end-to-end tests run the CLI: the test binary's link waits for it (LINK_DEPENDS), its objects
# do not (add_dependencies would hold every test compile until the CLI is linked).
set_property(TARGET fdcmac_tests APPEND PROPERTY LINK_DEPENDS $<TARGET_FILE:fdcmac>)
# The test files' own code is checks and small reference loops; its optimisation is most of their
# compile time (Catch2's expanded assertions) and little of their run time, which is in the
# library they test. So: -O1 beside a Release library, -O0 beside a sanitized one (-O1).
if(FDCMAC_SANITIZE)
  target_compile_options(fdcmac_tests PRIVATE -O0)
elseif(CMAKE_BUILD_TYPE STREQUAL "Release")
  target_compile_options(fdcmac_tests PRIVATE -O1)
endif()
# GCC 12 under -fsanitize=address reports a false -Wmaybe-uninitialized inside libstdc++'s
# <regex>, which Catch2's main instantiates; it is not our code.
if(FDCMAC_SANITIZE AND CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
if(FDCMAC_PCH)
  # Catch2's single header is most of each test file's compile time. main.cpp defines
  # CATCH_CONFIG_MAIN before it includes Catch2, which a precompiled catch.hpp would skip: it
  # compiles on its own.
  target_precompile_headers(fdcmac_tests PRIVATE
    <algorithm> <cmath> <filesystem> <stdexcept> <string> <vector>
    <catch2/catch.hpp> <Eigen/Core> <fmt/format.h> <yaml-cpp/yaml.h>)
  set_source_files_properties(main.cpp PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
endif()
# Unity build (FDCMAC_UNITY, cmake/unity.cmake): the test files compile one folder to a translation unit
# (tests/unit/<folder>/, tests/e2e/), which parses the headers once per folder and instantiates
# Catch2's and Eigen's templates once per folder instead of once per file. The batches are
# computed, not listed: a new test file joins its folder's batch without an edit here. One batch
# per folder rather than batches of at most 8: a cold compile of the unit/model folder (20 files)
# took 73.3 CPU s in 3 batches and 52.5 in one with GCC at -O1 (Release tree), 43.5 and 28.3 with
# clang at -O0 under the sanitizers, the templates the batches shared being instantiated and
# compiled once (docs/performance.md). Files of one folder must not define the same name at
# file scope (anonymous namespaces included): share a helper in a tests/*.hpp or give it a name
# that says whose it is.
if(FDCMAC_UNITY)
  foreach(file IN LISTS FDCMAC_TEST_SOURCES)
    get_filename_component(dir ${file} DIRECTORY)
    file(RELATIVE_PATH folder ${CMAKE_CURRENT_SOURCE_DIR} ${dir})
    string(REPLACE "/" "_" group "tests_${folder}")
    set_source_files_properties(${file} PROPERTIES UNITY_GROUP ${group})
  endforeach()
  fdcmac_unity(fdcmac_tests BASE ${CMAKE_CURRENT_SOURCE_DIR} GROUPS)
endif()

# ctest labels and costs from the Catch2 tags (scripts/test):
#   long          the beyond-the-thesis regression, ~100 s of -j 2 runs: COST makes ctest start it first;
#   release_only  [regression] reruns and report checks, [plots] (Python), [slow] the longest learning
#                 runs and closed loops (scripts/test lists them and why): the Release pass runs
#                 them, the sanitizer pass does not;
#   unit          everything else: both passes. Its closed-loop and sweep cases ([sim], [batch]: the
#                 longest under the sanitizers) get a COST, so that a clean clone's ctest, which has
#                 no timings yet, starts them first and the short ones fill the end (-j 2).
# The groups are disjoint and together every test case.
catch_discover_tests(fdcmac_tests TEST_SPEC "[regression][beyond]"
                     PROPERTIES LABELS "long;release_only" COST 1000)
catch_discover_tests(fdcmac_tests TEST_SPEC "[regression]~[beyond],[plots],[slow]~[regression]"
                     PROPERTIES LABELS "release_only" COST 100)
catch_discover_tests(fdcmac_tests TEST_SPEC "[sim]~[regression]~[plots]~[slow],[batch]~[sim]~[regression]~[plots]~[slow]"
                     PROPERTIES LABELS "unit" COST 10)
catch_discover_tests(fdcmac_tests TEST_SPEC "~[sim]~[batch]~[regression]~[plots]~[slow]" PROPERTIES LABELS "unit")
