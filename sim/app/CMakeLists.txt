add_executable(hexswarm main.cpp verbs.cpp run_verb.cpp compare_verb.cpp validate_verb.cpp sweep_verb.cpp
               info_verb.cpp import_verb.cpp view_verb.cpp)
# A front end: wiring over the use cases, with the shipped components.
target_link_libraries(hexswarm PRIVATE hexswarm::usecases hexswarm::behaviors CLI11::CLI11 hexswarm_warnings)
# At the top of the build tree, so that the README's commands read ./build/hexswarm.
set_target_properties(hexswarm PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
