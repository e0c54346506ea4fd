add_library(hexswarm_sim
  src/hex.cpp
  src/options.cpp
  src/registry.cpp
  src/scenario.cpp
  src/topology.cpp
  src/knowledge.cpp
  src/grid_run.cpp
  src/motion_world.cpp
  src/motion_run.cpp
  src/report.cpp
  src/batch.cpp
  src/tasks.cpp
  src/courier.cpp)
add_library(hexswarm::sim ALIAS hexswarm_sim)
target_include_directories(hexswarm_sim PUBLIC include)
target_link_libraries(hexswarm_sim
  PUBLIC hexswarm::robots nlohmann_json::nlohmann_json Threads::Threads box2d::box2d
  PRIVATE OpenMP::OpenMP_CXX
  PRIVATE yaml-cpp Boost::headers hexswarm_warnings)
