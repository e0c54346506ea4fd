add_library(hexswarm_api src/options.cpp src/registry.cpp src/scenario.cpp src/strategy.cpp src/tasks.cpp)
add_library(hexswarm::api ALIAS hexswarm_api)
set_target_properties(hexswarm_api PROPERTIES HEXSWARM_FLOOR
  "what components plug into: the scenario as typed data, options and the registry, Strategy, Pilot, TaskAllocator, Observer, Frame and series")
target_include_directories(hexswarm_api PUBLIC include)
target_link_libraries(hexswarm_api PUBLIC hexswarm::radio PRIVATE hexswarm_warnings)
