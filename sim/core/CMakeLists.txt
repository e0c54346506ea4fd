add_library(hexswarm_core src/hex.cpp src/metric_layout.cpp src/words.cpp src/files.cpp)
add_library(hexswarm::core ALIAS hexswarm_core)
set_target_properties(hexswarm_core PROPERTIES HEXSWARM_FLOOR
  "ids and ticks, hex geometry (in cells and in metres), seeded random streams, copy-on-write blocks, words for messages, files written whole or not at all")
target_include_directories(hexswarm_core PUBLIC include)
target_link_libraries(hexswarm_core PUBLIC Eigen3::Eigen PRIVATE hexswarm_warnings)
