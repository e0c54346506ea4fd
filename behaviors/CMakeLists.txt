add_library(hexswarm_behaviors
  src/gebea.cpp
  src/cohesive.cpp
  src/frontier.cpp
  src/parallel_alignment.cpp
  src/components.cpp
  src/cell_choice.cpp
  src/reactive_pilot.cpp
  src/oracle_allocation.cpp
  src/patrol.cpp
  src/roaming_allocation.cpp)
add_library(hexswarm::behaviors ALIAS hexswarm_behaviors)
set_target_properties(hexswarm_behaviors PROPERTIES HEXSWARM_FLOOR
  "decisions: the strategies, task allocators and pilots, each registered with its options")
target_include_directories(hexswarm_behaviors PUBLIC include)
target_link_libraries(hexswarm_behaviors PUBLIC hexswarm::api PRIVATE hexswarm_warnings)
