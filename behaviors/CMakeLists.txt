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
target_include_directories(hexswarm_behaviors PUBLIC include)
target_link_libraries(hexswarm_behaviors PUBLIC hexswarm::model PRIVATE hexswarm_warnings)
