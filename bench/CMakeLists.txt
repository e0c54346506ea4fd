find_package(benchmark REQUIRED)
add_executable(hexswarm_bench bench_grid.cpp)
target_link_libraries(hexswarm_bench PRIVATE hexswarm::io hexswarm::behaviors benchmark::benchmark hexswarm_warnings)
target_compile_definitions(hexswarm_bench PRIVATE HEXSWARM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(hexswarm_bench_render bench_render.cpp)
target_link_libraries(hexswarm_bench_render PRIVATE hexswarm::render benchmark::benchmark hexswarm_warnings)

add_executable(hexswarm_bench_motion bench_motion.cpp)
target_link_libraries(hexswarm_bench_motion PRIVATE hexswarm::engine hexswarm::behaviors hexswarm_warnings)

# Box2D 2.4.1 (Debian's, as the motion level uses it) against v3.1.1 (vendored) on one recorded workload.
add_executable(engine_replay_v2 engine_replay_v2.cpp)
target_link_libraries(engine_replay_v2 PRIVATE box2d::box2d hexswarm_warnings)
add_executable(engine_replay_v3 engine_replay_v3.cpp)
target_link_libraries(engine_replay_v3 PRIVATE box2d_v3 Threads::Threads hexswarm_warnings)
target_include_directories(engine_replay_v3 PRIVATE "${BOX2D_V3_INCLUDE_DIR}")
