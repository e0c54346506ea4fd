add_library(hexswarm_usecases src/checks.cpp src/output_dir.cpp src/run.cpp src/compare.cpp src/sweep.cpp src/engines.cpp
            src/import.cpp
            src/view.cpp)
add_library(hexswarm::usecases ALIAS hexswarm_usecases)
set_target_properties(hexswarm_usecases PROPERTIES HEXSWARM_FLOOR
  "what a user asks for, the same from the command line and from Python: run, compare, validate, sweep (and its engines), import, view; the checks before anything runs")
target_include_directories(hexswarm_usecases PUBLIC include)
target_link_libraries(hexswarm_usecases PUBLIC hexswarm::io hexswarm::render
                      PRIVATE PkgConfig::HTTPLIB Boost::headers Threads::Threads hexswarm_warnings)
