# sim/ is split by concern, bottom to top; each library's public headers are in its own include/ and
# its dependencies on other libraries are PRIVATE unless its headers need them. No library includes one
# above it (tests/check_layers.py checks the includes, as the test Layering.NoLibraryIncludesOneAboveIt).
#
#   hex          hex geometry (in cells and in metres), seeded random streams
#   model        options and the registry, the scenario as typed data, radio topology, knowledge,
#                tasks: the interfaces behaviors/ implement (Strategy, Sensors, Pilot, TaskAllocator)
#   mission      the loop both levels share, its observers, the grid level
#   motion       the motion level: Box2D bodies (PRIVATE), OpenMP for sensing and steering
#   scenario_io  reading scenario and sweep files: yaml-cpp (PRIVATE)
#   report       summary.json, coverage.csv, compare.json, batches, traces: nlohmann_json, Boost.Math, zlib (PRIVATE)
#   runner       one run of a strategy at a level, with its pilot and allocator (the CLI's and Python's)
#   sweep        a sweep's plan, its jobs and their results, gather's tables: nlohmann_json (PRIVATE)
#   rcrs         importing RoboCup Rescue maps and scenarios: pugixml, Boost.Geometry (PRIVATE)

add_library(hexswarm_hex hex/src/hex.cpp hex/src/metric_layout.cpp)
add_library(hexswarm::hex ALIAS hexswarm_hex)
target_include_directories(hexswarm_hex PUBLIC hex/include)
target_link_libraries(hexswarm_hex PUBLIC hexswarm::robots PRIVATE hexswarm_warnings)

add_library(hexswarm_model
  model/src/options.cpp
  model/src/registry.cpp
  model/src/scenario.cpp
  model/src/strategy.cpp
  model/src/topology.cpp
  model/src/knowledge.cpp
  model/src/courier.cpp
  model/src/tasks.cpp)
add_library(hexswarm::model ALIAS hexswarm_model)
target_include_directories(hexswarm_model PUBLIC model/include)
target_link_libraries(hexswarm_model PUBLIC hexswarm::hex PRIVATE hexswarm_warnings)

add_library(hexswarm_mission mission/src/grid_run.cpp mission/src/memory_estimate.cpp)
add_library(hexswarm::mission ALIAS hexswarm_mission)
target_include_directories(hexswarm_mission PUBLIC mission/include)
target_link_libraries(hexswarm_mission PUBLIC hexswarm::model PRIVATE hexswarm_warnings)

add_library(hexswarm_motion motion/src/motion_world.cpp motion/src/proximity.cpp motion/src/motion_run.cpp)
add_library(hexswarm::motion ALIAS hexswarm_motion)
target_include_directories(hexswarm_motion PUBLIC motion/include)
target_link_libraries(hexswarm_motion PUBLIC hexswarm::mission PRIVATE box2d::box2d OpenMP::OpenMP_CXX hexswarm_warnings)

add_library(hexswarm_scenario_io scenario_io/src/scenario_reader.cpp scenario_io/src/sweep_reader.cpp)
add_library(hexswarm::scenario_io ALIAS hexswarm_scenario_io)
target_include_directories(hexswarm_scenario_io PUBLIC scenario_io/include)
target_link_libraries(hexswarm_scenario_io PUBLIC hexswarm::model PRIVATE yaml-cpp hexswarm_warnings)

add_library(hexswarm_report report/src/report.cpp report/src/batch.cpp report/src/trace.cpp)
add_library(hexswarm::report ALIAS hexswarm_report)
target_include_directories(hexswarm_report PUBLIC report/include)
target_link_libraries(hexswarm_report PUBLIC hexswarm::mission
                      PRIVATE nlohmann_json::nlohmann_json Boost::headers Threads::Threads ZLIB::ZLIB hexswarm_warnings)
# A JSON value must never turn into a string unasked (summary_json's text once came out as a conversion).
target_compile_definitions(hexswarm_report PRIVATE JSON_USE_IMPLICIT_CONVERSIONS=0)

add_library(hexswarm_runner runner/src/runner.cpp)
add_library(hexswarm::runner ALIAS hexswarm_runner)
target_include_directories(hexswarm_runner PUBLIC runner/include)
target_link_libraries(hexswarm_runner PUBLIC hexswarm::motion PRIVATE hexswarm_warnings)

add_library(hexswarm_sweep sweep/src/plan.cpp sweep/src/gather.cpp)
add_library(hexswarm::sweep ALIAS hexswarm_sweep)
target_include_directories(hexswarm_sweep PUBLIC sweep/include)
target_link_libraries(hexswarm_sweep PUBLIC hexswarm::scenario_io hexswarm::report
                      PRIVATE nlohmann_json::nlohmann_json hexswarm_warnings)
target_compile_definitions(hexswarm_sweep PRIVATE JSON_USE_IMPLICIT_CONVERSIONS=0)

add_library(hexswarm_rcrs rcrs/src/rcrs_files.cpp rcrs/src/rcrs_import.cpp rcrs/src/scenario_text.cpp)
add_library(hexswarm::rcrs ALIAS hexswarm_rcrs)
target_include_directories(hexswarm_rcrs PUBLIC rcrs/include)
target_link_libraries(hexswarm_rcrs PUBLIC hexswarm::hex PRIVATE pugixml::pugixml Boost::headers hexswarm_warnings)
