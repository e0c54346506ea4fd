add_library(hexswarm_radio src/topology.cpp src/knowledge.cpp src/courier.cpp)
add_library(hexswarm::radio ALIAS hexswarm_radio)
set_target_properties(hexswarm_radio PROPERTIES HEXSWARM_FLOOR
  "the radio: its settings, who hears whom (topology), how beliefs travel (knowledge), messages hop by hop (courier)")
target_include_directories(hexswarm_radio PUBLIC include)
target_link_libraries(hexswarm_radio PUBLIC hexswarm::robots PRIVATE Boost::headers hexswarm_warnings)
