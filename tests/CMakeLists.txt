find_package(GTest REQUIRED)
add_executable(hexswarm_tests
  task_test.cpp
  roaming_test.cpp motion_test.cpp hex_test.cpp belief_test.cpp topology_test.cpp knowledge_test.cpp gebea_test.cpp parallel_alignment_test.cpp scenario_test.cpp cli_test.cpp end_to_end_test.cpp render_test.cpp failure_test.cpp report_test.cpp registry_test.cpp observer_test.cpp grid_level_test.cpp frontier_test.cpp
  fuzz_regression_test.cpp fuzz/scenario_input.cpp signal_test.cpp memory_test.cpp guide_test.cpp sweep_test.cpp rcrs_test.cpp map_import_test.cpp trace_test.cpp
  cohesive_test.cpp crowd_test.cpp censoring_test.cpp provenance_test.cpp output_dir_test.cpp knowledge_oracle_test.cpp
  civilians_test.cpp fire_test.cpp)
target_link_libraries(hexswarm_tests PRIVATE hexswarm::usecases hexswarm::behaviors
                      hexswarm::render nlohmann_json::nlohmann_json ZLIB::ZLIB GTest::gtest_main
                      ${STB_LIBRARIES} hexswarm_warnings)
target_include_directories(hexswarm_tests SYSTEM PRIVATE ${STB_INCLUDE_DIRS})
target_include_directories(hexswarm_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(hexswarm_tests PRIVATE HEXSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                           HEXSWARM_BINARY="$<TARGET_FILE:hexswarm>")
add_dependencies(hexswarm_tests hexswarm)
include(GoogleTest)
gtest_discover_tests(hexswarm_tests DISCOVERY_TIMEOUT 60)

# The floors as the targets define them (build/layers.json, cmake/layers.cmake): no library includes a
# floor it does not use, and docs/architecture.md's table of floors is the build's.
add_test(NAME Layering.NoLibraryIncludesOneAboveIt COMMAND Python3::Interpreter
         "${PROJECT_SOURCE_DIR}/tests/check_layers.py" "${PROJECT_BINARY_DIR}/layers.json" "${PROJECT_SOURCE_DIR}")
add_test(NAME Docs.ArchitectureShowsTheBuildsFloors COMMAND Python3::Interpreter
         "${PROJECT_SOURCE_DIR}/tests/check_layers.py" "${PROJECT_BINARY_DIR}/layers.json" --check-doc
         "${PROJECT_SOURCE_DIR}/docs/architecture.md")
# The docs' data tables are their CSV's rendering (tools/doc_tables.py).
file(GLOB hexswarm_docs CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/docs/*.md" "${PROJECT_SOURCE_DIR}/docs/design/*.md")
add_test(NAME Docs.DataTablesAreTheirResultsRendered COMMAND Python3::Interpreter
         "${PROJECT_SOURCE_DIR}/tools/doc_tables.py" --check "${PROJECT_SOURCE_DIR}/README.md" ${hexswarm_docs})
# The shipped RoboCup Rescue cities are what the importer makes of their sources (scenarios/rcrs/).
add_test(NAME Rcrs.ShippedCitiesAreTheImportOfTheirSources
         COMMAND "${PROJECT_SOURCE_DIR}/scenarios/rcrs/convert.sh" "$<TARGET_FILE:hexswarm>" --check)
# The shipped maps are what the importer makes of them (scenarios/maps/).
add_test(NAME Maps.ShippedMapsAreTheImportOfTheirSources
         COMMAND "${PROJECT_SOURCE_DIR}/scenarios/maps/convert.sh" "$<TARGET_FILE:hexswarm>" --check)
# Every field the program writes is in docs/outputs.md.
add_test(NAME Docs.OutputsAreAllDocumented COMMAND Python3::Interpreter
         "${PROJECT_SOURCE_DIR}/tests/check_outputs_doc.py" "$<TARGET_FILE:hexswarm>" "${PROJECT_SOURCE_DIR}")

# The own-strategy guide's code, compiled as it stands on the page (docs/guide-own-strategy.md): every
# ```cpp block whose first line is `// file: behaviors/src/NAME.cpp` becomes a source of the tests.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
set(guide "${PROJECT_SOURCE_DIR}/docs/guide-own-strategy.md")
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${guide}")
execute_process(COMMAND "${Python3_EXECUTABLE}" "${CMAKE_CURRENT_SOURCE_DIR}/extract_guide_code.py" "${guide}"
                        "${CMAKE_CURRENT_BINARY_DIR}/guide"
                OUTPUT_VARIABLE guide_sources OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
string(REPLACE "\n" ";" guide_sources "${guide_sources}")
target_sources(hexswarm_tests PRIVATE ${guide_sources})
# The first-scenario guide, run as a reader would (docs/guide-first-scenario.md).
add_test(NAME Docs.FirstScenarioGuideRuns COMMAND Python3::Interpreter
         "${PROJECT_SOURCE_DIR}/tests/check_guide_first.py" "$<TARGET_FILE:hexswarm>" "${PROJECT_SOURCE_DIR}")

# The replay viewer in headless Chromium (tests/browser: node's test runner and puppeteer-core, which
# scripts/bootstrap.sh installs).
add_test(NAME Browser.Viewer COMMAND node --test "${PROJECT_SOURCE_DIR}/tests/browser/viewer.test.mjs")
set_tests_properties(Browser.Viewer PROPERTIES ENVIRONMENT "HEXSWARM_BINARY=$<TARGET_FILE:hexswarm>" TIMEOUT 300)

# The Python module (tests/python, pytest) against the command line.
if(TARGET hexswarm_python)
  add_test(NAME Python.Module COMMAND Python3::Interpreter -m pytest -q -p no:cacheprovider
           "${PROJECT_SOURCE_DIR}/tests/python")
  set_tests_properties(Python.Module PROPERTIES ENVIRONMENT
                       "PYTHONPATH=${PROJECT_BINARY_DIR}/python;HEXSWARM_BINARY=$<TARGET_FILE:hexswarm>")
endif()
