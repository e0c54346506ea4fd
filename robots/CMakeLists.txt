add_library(hexswarm_robots src/belief.cpp)
add_library(hexswarm::robots ALIAS hexswarm_robots)
target_include_directories(hexswarm_robots PUBLIC include)
target_link_libraries(hexswarm_robots PUBLIC absl::flat_hash_map PRIVATE hexswarm_warnings)
