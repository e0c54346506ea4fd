cmake_minimum_required(VERSION 3.25)
project(hexswarm VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HEXSWARM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HEXSWARM_BENCH "Build the benchmarks under bench/" ON)

find_package(absl REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(box2d REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(OpenMP REQUIRED)
find_package(PNG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED stb)

# Warnings are errors on our own targets only (PRIVATE), never on the dependencies' headers.
# -Wno-restrict: GCC 12 reports impossible overlaps inside std::string concatenation at -O3 (GCC bug
# 105329), which would otherwise fail the build on correct code.
add_library(hexswarm_warnings INTERFACE)
target_compile_options(hexswarm_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion -Wno-restrict -Werror)
if(HEXSWARM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

add_subdirectory(robots)
add_subdirectory(sim)
add_subdirectory(behaviors)
add_subdirectory(render)
add_subdirectory(sim/app)

if(PROJECT_IS_TOP_LEVEL)
  enable_testing()
  add_subdirectory(tests)
  if(HEXSWARM_BENCH)
    add_subdirectory(bench)
  endif()
endif()
