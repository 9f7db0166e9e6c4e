# The fdcmac command-line program: one file per subcommand.
file(GLOB FDCMAC_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(fdcmac ${FDCMAC_APP_SOURCES})
target_link_libraries(fdcmac PRIVATE fdcmac::core CLI11::CLI11 fdcmac_warnings)
# Unity build (FDCMAC_UNITY): every subcommand file includes CLI11, whose header-only code each
# translation unit compiled again (6 files, 78 CPU s with the precompiled header, Release); one
# translation unit for the whole program compiles it once (22 CPU s), and a precompiled header
# read by one translation unit only costs its own 9 s. A new file joins it by itself; names at
# file scope (anonymous namespaces included) must then differ between the files, or the build
# fails naming the clash.
if(FDCMAC_UNITY)
  target_include_directories(fdcmac PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})  # the batch's BASE
  fdcmac_unity(fdcmac BASE ${CMAKE_CURRENT_SOURCE_DIR} BATCH_SIZE 0)
elseif(FDCMAC_PCH)
  target_precompile_headers(fdcmac PRIVATE <string> <vector> <CLI/CLI.hpp> <Eigen/Core> <fmt/format.h>)
endif()

if(FDCMAC_BUILD_BENCH)
  # Benchmarks print figures; they are never timed assertions.
  file(GLOB FDCMAC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  if(FDCMAC_BENCH_SOURCES)
    add_executable(fdcmac-bench ${FDCMAC_BENCH_SOURCES})
    target_link_libraries(fdcmac-bench PRIVATE fdcmac::core CLI11::CLI11 fdcmac_warnings)
    # One translation unit, like the program: its six files each compiled CLI11 and the
    # simulation headers again (75 CPU s, Release).
    if(FDCMAC_UNITY)
      target_include_directories(fdcmac-bench PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
      fdcmac_unity(fdcmac-bench BASE ${CMAKE_CURRENT_SOURCE_DIR} BATCH_SIZE 0)
    endif()
  endif()
endif()
