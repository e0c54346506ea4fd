add_library(hexswarm_robots src/belief.cpp src/diff_drive.cpp src/presence_log.cpp)
add_library(hexswarm::robots ALIAS hexswarm_robots)
target_include_directories(hexswarm_robots PUBLIC include)
target_link_libraries(hexswarm_robots PUBLIC absl::flat_hash_map absl::inlined_vector Eigen3::Eigen PRIVATE hexswarm_warnings)
