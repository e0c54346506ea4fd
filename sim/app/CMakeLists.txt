add_executable(hexswarm main.cpp)
target_link_libraries(hexswarm PRIVATE hexswarm::sim hexswarm::behaviors CLI11::CLI11 hexswarm_warnings)
