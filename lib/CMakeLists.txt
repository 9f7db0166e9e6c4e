# The core library: one concept per file, grouped by folder under lib/fdcmac/ (see docs/architecture.md).
file(GLOB_RECURSE FDCMAC_CORE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fdcmac/*.cpp)
add_library(fdcmac_core STATIC ${FDCMAC_CORE_SOURCES})
add_library(fdcmac::core ALIAS fdcmac_core)
target_compile_features(fdcmac_core PUBLIC cxx_std_17)
target_include_directories(fdcmac_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(fdcmac_core PUBLIC Eigen3::Eigen yaml-cpp fmt::fmt nlohmann_json::nlohmann_json PRIVATE fdcmac_warnings)
# KDL and urdfdom stay private: only model/urdf_arm.cpp includes them (its own flags, so the
# other files' compile commands, and their ccache entries, do not change).
# The compiler's own include directories (/usr/include on Debian) must not be repeated: -I
# /usr/include breaks libstdc++'s #include_next.
set(FDCMAC_DESCRIPTION_INCLUDES ${FDCMAC_KDL_INCLUDE_DIR} ${FDCMAC_URDFDOM_INCLUDE_DIR})
list(REMOVE_ITEM FDCMAC_DESCRIPTION_INCLUDES ${CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES})
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/fdcmac/model/urdf_arm.cpp PROPERTIES INCLUDE_DIRECTORIES
  "${FDCMAC_DESCRIPTION_INCLUDES}")
target_link_libraries(fdcmac_core PRIVATE ${FDCMAC_URDFDOM_LIBRARY} ${FDCMAC_KDL_LIBRARY} ${FDCMAC_CONSOLE_BRIDGE_LIBRARY})
target_compile_definitions(fdcmac_core PUBLIC FDCMAC_VERSION="${PROJECT_VERSION}")
if(FDCMAC_PCH)
  target_precompile_headers(fdcmac_core PRIVATE
    <algorithm> <cmath> <cstdint> <filesystem> <stdexcept> <string> <vector>
    <Eigen/Core> <fmt/format.h> <yaml-cpp/yaml.h>)
endif()
