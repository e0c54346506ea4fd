add_executable(hexswarm main.cpp engines.cpp import_verb.cpp view_verb.cpp)
# The command line is the one place that knows every library.
target_link_libraries(hexswarm PRIVATE hexswarm::behaviors hexswarm::io
                      hexswarm::render nlohmann_json::nlohmann_json CLI11::CLI11 PkgConfig::HTTPLIB Boost::headers hexswarm_warnings)
# At the top of the build tree, so that the README's commands read ./build/hexswarm.
set_target_properties(hexswarm PROPERTIES RUNTIME_OUTPUT_DIRECTORY "${PROJECT_BINARY_DIR}")
