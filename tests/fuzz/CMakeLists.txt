# The libFuzzer target (top-level HEXSWARM_FUZZ=ON only). Run: build-fuzz/tests/fuzz/scenario_fuzz CORPUS_DIR
add_executable(scenario_fuzz scenario_fuzz.cpp scenario_input.cpp)
target_link_libraries(scenario_fuzz PRIVATE hexswarm::io hexswarm::behaviors hexswarm_warnings)
target_link_options(scenario_fuzz PRIVATE -fsanitize=fuzzer)
