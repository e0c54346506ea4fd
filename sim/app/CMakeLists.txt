add_executable(hexswarm main.cpp)
target_link_libraries(hexswarm PRIVATE hexswarm::sim hexswarm::behaviors hexswarm::render CLI11::CLI11 hexswarm_warnings)
# At the top of the build tree, so that the README's commands read ./build/hexswarm.
set_target_properties(hexswarm PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
