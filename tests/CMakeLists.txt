find_package(Catch2 2.13 REQUIRED)
include(Catch)

# One executable; each lib/fdcmac/<name> has its tests/<name>_test.cpp.
file(GLOB FDCMAC_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(fdcmac_tests main.cpp ${FDCMAC_TEST_SOURCES})
target_link_libraries(fdcmac_tests PRIVATE fdcmac::core Catch2::Catch2 fdcmac_warnings)
target_compile_definitions(fdcmac_tests PRIVATE
  FDCMAC_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  FDCMAC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  FDCMAC_CLI_PATH="$<TARGET_FILE:fdcmac>")
add_dependencies(fdcmac_tests fdcmac)
# GCC 12 under -fsanitize=address reports a false -Wmaybe-uninitialized inside libstdc++'s
# <regex>, which Catch2's main instantiates; it is not our code.
if(FDCMAC_SANITIZE)
  set_source_files_properties(main.cpp PROPERTIES COMPILE_OPTIONS -Wno-maybe-uninitialized)
endif()
catch_discover_tests(fdcmac_tests)
