add_library(hexswarm_robots src/belief.cpp src/diff_drive.cpp src/presence_log.cpp)
add_library(hexswarm::robots ALIAS hexswarm_robots)
set_target_properties(hexswarm_robots PROPERTIES HEXSWARM_FLOOR
  "what a robot is: its belief (status map and table), the team's presence log, its differential drive")
target_include_directories(hexswarm_robots PUBLIC include)
target_link_libraries(hexswarm_robots PUBLIC hexswarm::core absl::flat_hash_map absl::inlined_vector PRIVATE hexswarm_warnings)
