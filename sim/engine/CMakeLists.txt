add_library(hexswarm_engine
  src/civilians.cpp
  src/fire.cpp
  src/grid_run.cpp
  src/memory_estimate.cpp
  src/motion_world.cpp
  src/physics_box2d_v2.cpp
  src/physics_box2d_v3.cpp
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
                      PRIVATE box2d::box2d box2d_v3 Threads::Threads hexswarm_warnings)
# Box2D v3's headers are named as 2.4.1's: only its own source file reads them, from the vendored copy.
set_source_files_properties(src/physics_box2d_v3.cpp PROPERTIES INCLUDE_DIRECTORIES
                            "${BOX2D_V3_INCLUDE_DIR}")
