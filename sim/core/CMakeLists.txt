# The version, made at every build (cmake/version.cmake): the file changes only with the version.
set(version_cpp "${CMAKE_CURRENT_BINARY_DIR}/version.cpp")
add_custom_target(hexswarm_version_source
  COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DOUT=${version_cpp}"
          "-DFALLBACK=${PROJECT_VERSION}" -P "${PROJECT_SOURCE_DIR}/cmake/version.cmake"
  BYPRODUCTS "${version_cpp}"
  COMMENT "The version from git describe")
add_library(hexswarm_core src/hex.cpp src/metric_layout.cpp src/words.cpp src/files.cpp src/sha256.cpp src/cores.cpp "${version_cpp}")
add_dependencies(hexswarm_core hexswarm_version_source)
add_library(hexswarm::core ALIAS hexswarm_core)
set_target_properties(hexswarm_core PROPERTIES HEXSWARM_FLOOR
  "ids and ticks, hex geometry (in cells and in metres), seeded random streams, copy-on-write blocks, words for messages, files written whole or not at all, the version and SHA-256, the cores idle now")
target_include_directories(hexswarm_core PUBLIC include)
target_link_libraries(hexswarm_core PUBLIC Eigen3::Eigen PRIVATE OpenSSL::Crypto hexswarm_warnings)
