# The fdcmac command-line program: one file per subcommand.
file(GLOB FDCMAC_APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(fdcmac ${FDCMAC_APP_SOURCES})
target_link_libraries(fdcmac PRIVATE fdcmac::core CLI11::CLI11 fdcmac_warnings)
if(FDCMAC_PCH)
  target_precompile_headers(fdcmac PRIVATE <string> <vector> <CLI/CLI.hpp> <Eigen/Core> <fmt/format.h>)
endif()

if(FDCMAC_BUILD_BENCH)
  # Benchmarks print figures; they are never timed assertions.
  file(GLOB FDCMAC_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bench/*.cpp)
  if(FDCMAC_BENCH_SOURCES)
    add_executable(fdcmac-bench ${FDCMAC_BENCH_SOURCES})
    target_link_libraries(fdcmac-bench PRIVATE fdcmac::core CLI11::CLI11 fdcmac_warnings)
  endif()
endif()
