find_package(Catch2 2.13 REQUIRED)
include(Catch)

# One executable; each lib/fdcmac/<name> has its tests/<name>_test.cpp.
file(GLOB FDCMAC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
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
add_dependencies(fdcmac_tests fdcmac)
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
# Unity build (FDCMAC_UNITY): the test files listed below compile about 8 to a translation unit,
# which parses the headers once per group and instantiates Catch2's and Eigen's templates once per
# group instead of once per file (30 % less CPU for these files). Files in one group must not define
# the same name at file scope (anonymous namespaces included): share a helper in a tests/*.hpp or
# give it a name that says whose it is. A test file in no group (a new one, main.cpp) compiles on
# its own; add it to a group once it builds there.
if(FDCMAC_UNITY)
  set_target_properties(fdcmac_tests PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
  set(FDCMAC_TEST_UNITY_GROUPS
      "architecture arm_kinematics arm_model arm_regressor arm atomic_file baseline_controllers batch cli"
      "cmac column_sink computed_torque config_docs config_schema controller_registry crash_consistency csv"
      "experiment_config file_reader forward_cmac_readings forward_cmac_shared_activation forward_cmac forward_model_score job_plan json"
      "hurwitz lyapunov outputs_docs plant_config plant plot_scripts regression reproduction_report result_compare"
      "rk4 robust_update run_directory shipped_configs simulator square_task sweep trig_memo yaml_reader"
      "arm_perturbation cartesian_paths description_config experiment_seeds file_path forward_cmac_n_config joint_task"
      "forward_cmac_n forward_cmac_n_sim joint_sinusoids_path min_jerk path_config provenance seed_stream urdf_arm"
      "path_schedule rigid_body_chain simulator_n sinusoid_sum sweep_summary thesis_from_urdf two_link_dynamics waypoints_spline"
      "cartesian_joint_reference path_placement_config slotine_li_n urdf_arm_regressor slurm_command table_command")
  set(group 0)
  foreach(names IN LISTS FDCMAC_TEST_UNITY_GROUPS)
    separate_arguments(names)
    foreach(name IN LISTS names)
      set_source_files_properties(${name}_test.cpp PROPERTIES UNITY_GROUP tests_${group})
    endforeach()
    math(EXPR group "${group} + 1")
  endforeach()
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
