find_package(benchmark REQUIRED)
add_executable(hexswarm_bench bench_grid.cpp)
target_link_libraries(hexswarm_bench PRIVATE hexswarm::io hexswarm::behaviors benchmark::benchmark hexswarm_warnings)
target_compile_definitions(hexswarm_bench PRIVATE HEXSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(hexswarm_bench_render bench_render.cpp)
target_link_libraries(hexswarm_bench_render PRIVATE hexswarm::render benchmark::benchmark hexswarm_warnings)

add_executable(hexswarm_bench_motion bench_motion.cpp)
target_link_libraries(hexswarm_bench_motion PRIVATE hexswarm::engine hexswarm::behaviors hexswarm_warnings)
