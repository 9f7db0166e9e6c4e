# The core library: one concept per file, grouped by folder under lib/fdcmac/ (see docs/architecture.md).
file(GLOB_RECURSE FDCMAC_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fdcmac/*.cpp)
# In a fuzz tree (FDCMAC_FUZZ: the sanitizer tree of scripts/test), libFuzzer's coverage
# instrumentation (fuzzer-no-link) goes only where the fuzz targets run: reading configs, paths,
# robot descriptions, CSV, JSON and YAML, and building what a config describes. The files the
# fuzz targets never run (the closed loop, the controllers' and plants' step code, the batch and
# its outputs: FDCMAC_UNFUZZED below) compile without it, in a library part of their own, so
# the unit tests built in the same tree run that code without a hook on every comparison, and
# it compiles in about 30 % less time (a control batch: 73.4 -> 52.5 CPU s). Which files the
# fuzz targets run was measured with libFuzzer's -print_coverage=1 over the seeds
# (docs/performance.md); a file not matched here keeps the coverage.
set(FDCMAC_UNFUZZED
  "sim/.*"
  ".*_(serial|two_link)[.]cpp"
  "cmac/robust_update[.]cpp"
  "control/(cmac_network|forward_cmac_columns|ilc_filter|joint_gains|parameter_projection|trained_cells)[.]cpp"
  "experiment/(batch|experiment|job_plan|provenance|run_directory|sample_statistics|sweep_results|sweep_summary|tracking_failure)[.]cpp"
  "model/(arm_regressor|disturbance|disturbance_tape|gaussian_noise|two_link_dynamics|urdf_arm_regressor)[.]cpp")
# What every library file compiles with and what the library gives its users, for both of its
# parts (fdcmac_core and, in a fuzz tree, the object library of its fuzzed files).
function(fdcmac_core_usage target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  target_include_directories(${target} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${target} PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt nlohmann_json::nlohmann_json
                        PRIVATE Boost::headers fdcmac_warnings)
  target_compile_definitions(${target} PUBLIC FDCMAC_VERSION="${PROJECT_VERSION}")
endfunction()
# Unity batches (FDCMAC_UNITY, below): 8 files in Release; 16 in a sanitizer tree, whose clang
# -O1 compile re-parses the common headers (≈ 2.7 CPU s) and re-instantiates the shared templates
# once per batch, and whose step speed no test measures.
set(FDCMAC_LIB_BATCH_SIZE 8)
if(FDCMAC_SANITIZE)
  set(FDCMAC_LIB_BATCH_SIZE 16)
  # The chain's unrolled RNE costs clang more inside a batch than alone (its batch 84.6 CPU s,
  # the batch without it 34.6 and the file alone 39.5): it compiles alone.
  set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/fdcmac/model/rigid_body_chain.cpp
                              PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()
set(FDCMAC_CORE_FUZZED "")
if(FDCMAC_FUZZ)
  foreach(source IN LISTS FDCMAC_CORE_SOURCES)
    file(RELATIVE_PATH name ${CMAKE_CURRENT_SOURCE_DIR}/fdcmac ${source})
    set(fuzzed ON)
    foreach(pattern IN LISTS FDCMAC_UNFUZZED)
      if(name MATCHES "^${pattern}$")
        set(fuzzed OFF)
      endif()
    endforeach()
    if(fuzzed)
      list(APPEND FDCMAC_CORE_FUZZED ${source})
    endif()
  endforeach()
  list(REMOVE_ITEM FDCMAC_CORE_SOURCES ${FDCMAC_CORE_FUZZED})
  add_library(fdcmac_core_fuzzed OBJECT ${FDCMAC_CORE_FUZZED})
  fdcmac_core_usage(fdcmac_core_fuzzed)
  # Eigen's, the standard library's and fmt's out-of-line template code stays out
  # (tests/fuzz/coverage_ignorelist.txt says why).
  target_compile_options(fdcmac_core_fuzzed PRIVATE -fsanitize=fuzzer-no-link
    -fsanitize-coverage-ignorelist=${PROJECT_SOURCE_DIR}/tests/fuzz/coverage_ignorelist.txt)
  if(FDCMAC_UNITY)
    fdcmac_unity(fdcmac_core_fuzzed BASE ${CMAKE_CURRENT_SOURCE_DIR} BATCH_SIZE ${FDCMAC_LIB_BATCH_SIZE})
  endif()
  list(APPEND FDCMAC_CORE_SOURCES $<TARGET_OBJECTS:fdcmac_core_fuzzed>)
endif()
add_library(fdcmac_core STATIC ${FDCMAC_CORE_SOURCES})
add_library(fdcmac::core ALIAS fdcmac_core)
fdcmac_core_usage(fdcmac_core)
# KDL and urdfdom stay private: only model/urdf_arm*.cpp include them (through
# model/urdf_arm_impl.hpp; their own flags, so the other files' compile commands, and their
# ccache entries, do not change).
# The compiler's own include directories (/usr/include on Debian) must not be repeated: -I
# /usr/include breaks libstdc++'s #include_next.
set(FDCMAC_DESCRIPTION_INCLUDES ${FDCMAC_KDL_INCLUDE_DIR} ${FDCMAC_URDFDOM_INCLUDE_DIR})
list(REMOVE_ITEM FDCMAC_DESCRIPTION_INCLUDES ${CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES})
file(GLOB FDCMAC_DESCRIPTION_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fdcmac/model/urdf_arm*.cpp)
set_source_files_properties(${FDCMAC_DESCRIPTION_SOURCES} PROPERTIES INCLUDE_DIRECTORIES
  "${FDCMAC_DESCRIPTION_INCLUDES}" SKIP_UNITY_BUILD_INCLUSION ON)
target_link_libraries(fdcmac_core PRIVATE ${FDCMAC_URDFDOM_LIBRARY} ${FDCMAC_KDL_LIBRARY} ${FDCMAC_CONSOLE_BRIDGE_LIBRARY})
# Unity build (FDCMAC_UNITY, cmake/unity.cmake): the library's files compile 8 to a translation unit, in path order
# (so mostly one folder's files together). Each file otherwise instantiated the same Eigen, fmt,
# yaml-cpp and std::function templates again (ConfigSection<T> in every *_config.cpp): 432 CPU s
# of Release compile in 91 translation units, 204 s in 12 batches. Names at file scope
# (anonymous namespaces included) must differ within a batch, or the build fails naming the clash.
# model/urdf_arm*.cpp, with their own include directories (above), compile alone. So does
# model/plant_two_link.cpp, the RK4 step: in a batch GCC stopped inlining the inline
# Arm::state_derivative into it, and the computed-torque step went from 164 to 182 ns
# (fdcmac-bench; alone: 164). The other hot two-link instantiations of the one pipeline
# (docs/architecture.md) compile alone too: sim/simulator_two_link.cpp, the closed loop.
if(FDCMAC_UNITY)
  # The two-link instantiations of the forward CMAC and its score (one unit per instantiation,
  # *_two_link.cpp) are on the hot path too and compile alone for the same reason.
  set_source_files_properties(fdcmac/model/plant_two_link.cpp fdcmac/sim/simulator_two_link.cpp
    fdcmac/control/forward_cmac_two_link.cpp fdcmac/sim/forward_model_score_two_link.cpp
    PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
endif()
if(FDCMAC_PCH)
  target_precompile_headers(fdcmac_core PRIVATE
    <algorithm> <cmath> <cstdint> <filesystem> <stdexcept> <string> <vector>
    <Eigen/Core> <fmt/format.h> <yaml-cpp/yaml.h>)
endif()

# Build provenance (io/build_info.hpp, provenance.json): lib/build_info.cmake writes build_info.cpp
# on every build — git revision and dirty state at build time, compiler, build type, flags — and
# rewrites it only when that text changes. Run once here so the file exists at configure time.
string(TOUPPER "${CMAKE_BUILD_TYPE}" FDCMAC_BUILD_TYPE_UPPER)
set(FDCMAC_BUILD_FLAGS "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${FDCMAC_BUILD_TYPE_UPPER}}")
if(FDCMAC_SANITIZE)
  string(APPEND FDCMAC_BUILD_FLAGS " -fsanitize=address,undefined")
endif()
set(FDCMAC_BUILD_INFO_CPP ${CMAKE_CURRENT_BINARY_DIR}/generated/build_info.cpp)
set(FDCMAC_BUILD_INFO_COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${FDCMAC_BUILD_INFO_CPP}
    "-DCOMPILER=${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}" -DBUILD_TYPE=${CMAKE_BUILD_TYPE}
    "-DFLAGS=${FDCMAC_BUILD_FLAGS}" -P ${CMAKE_CURRENT_SOURCE_DIR}/build_info.cmake)
execute_process(COMMAND ${FDCMAC_BUILD_INFO_COMMAND})
add_custom_target(fdcmac_build_info COMMAND ${FDCMAC_BUILD_INFO_COMMAND} BYPRODUCTS ${FDCMAC_BUILD_INFO_CPP} VERBATIM)
add_dependencies(fdcmac_core fdcmac_build_info)
target_sources(fdcmac_core PRIVATE ${FDCMAC_BUILD_INFO_CPP})
# It compiles alone: its text changes with every commit, and in a unity batch it made the batch's
# other file (task/waypoints_path.cpp) miss the compiler cache on every new revision, in both trees.
set_source_files_properties(${FDCMAC_BUILD_INFO_CPP} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON SKIP_PRECOMPILE_HEADERS ON)
if(FDCMAC_UNITY)  # after the last source
  fdcmac_unity(fdcmac_core BASE ${CMAKE_CURRENT_SOURCE_DIR} BATCH_SIZE ${FDCMAC_LIB_BATCH_SIZE})
endif()
