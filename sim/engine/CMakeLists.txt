add_library(hexswarm_engine
  src/grid_run.cpp
  src/memory_estimate.cpp
  src/motion_world.cpp
  src/proximity.cpp
  src/worker_pool.cpp
  src/motion_run.cpp
  src/runner.cpp
  src/site.cpp
  src/batch.cpp)
add_library(hexswarm::engine ALIAS hexswarm_engine)
set_target_properties(hexswarm_engine PROPERTIES HEXSWARM_FLOOR
  "the mission loop both levels share and its observers, the grid level, the motion level (Box2D bodies), one run of a registered strategy, paired batches, the memory estimate")
target_include_directories(hexswarm_engine PUBLIC include)
target_link_libraries(hexswarm_engine PUBLIC hexswarm::api
                      PRIVATE box2d::box2d Threads::Threads hexswarm_warnings)
