add_library(hexswarm_io
  src/scenario_reader.cpp
  src/sweep_reader.cpp
  src/report.cpp
  src/trace.cpp
  src/plan.cpp
  src/gather.cpp
  src/rcrs_files.cpp
  src/rcrs_config.cpp
  src/hex_overlay.cpp
  src/rcrs_import.cpp
  src/occupancy.cpp
  src/map_import.cpp
  src/scenario_text.cpp)
add_library(hexswarm::io ALIAS hexswarm_io)
set_target_properties(hexswarm_io PROPERTIES HEXSWARM_FLOOR
  "files in and out: scenario and sweep files, summary.json, coverage.csv, compare.json, traces, a sweep's plan and tables, RoboCup Rescue's maps, occupancy grids and grid benchmarks")
target_include_directories(hexswarm_io PUBLIC include)
target_include_directories(hexswarm_io SYSTEM PRIVATE ${STB_INCLUDE_DIRS})
target_link_libraries(hexswarm_io PUBLIC hexswarm::engine
                      PRIVATE yaml-cpp nlohmann_json::nlohmann_json Boost::headers pugixml::pugixml ZLIB::ZLIB ${STB_LIBRARIES}
                              Threads::Threads hexswarm_warnings)
# A JSON value must never turn into a string unasked (summary_json's text once came out as a conversion).
target_compile_definitions(hexswarm_io PRIVATE JSON_USE_IMPLICIT_CONVERSIONS=0)
