cmake_minimum_required(VERSION 3.25)
project(hexswarm VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# The libraries go into the Python extension (a shared object) as well as the program.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(HEXSWARM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(HEXSWARM_BENCH "Build the benchmarks under bench/" ON)
option(HEXSWARM_FUZZ "Build only the libFuzzer target of the scenario reader (needs clang)" OFF)

find_package(absl REQUIRED)
find_package(Boost 1.74 REQUIRED)
find_package(box2d REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PNG REQUIRED)
find_package(ZLIB REQUIRED)
find_package(pugixml 1.11 REQUIRED)
find_package(OpenSSL REQUIRED)
# Debian's interpreter, for the Python module and the test scripts: its dist-packages hold python3-numpy
# and python3-pandas, which another interpreter on PATH (pyenv's) would not see.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 CONFIG REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
pkg_check_modules(STB REQUIRED stb)
pkg_check_modules(HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)

# Warnings are errors on our own targets only (PRIVATE), never on the dependencies' headers.
# -Wno-restrict: GCC 12 reports impossible overlaps inside std::string concatenation at -O3 (GCC bug
# 105329), which would otherwise fail the build on correct code. Clang has no such warning.
add_library(hexswarm_warnings INTERFACE)
target_compile_options(hexswarm_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                       -Wno-sign-conversion $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict> -Werror)
if(HEXSWARM_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The libraries, one a floor, bottom to top: each may use only those listed before it (its CMake
# dependencies say which), and its headers are included as hexswarm/<floor>/... Behaviours and rendering
# stand side by side on the api. docs/architecture.md's table of floors and the layering test are made
# from these targets (cmake/layers.cmake).
set(hexswarm_floors sim/core robots sim/radio sim/api behaviors render sim/engine sim/io sim/usecases)

# Vendored third-party code, built by our CMake (third_party/*/CMakeLists.txt says what and why).
add_subdirectory(third_party/box2d-v3)

if(HEXSWARM_FUZZ)
  # Our code instrumented for coverage and checked by ASan and UBSan; the fuzzer links its own main.
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "HEXSWARM_FUZZ needs clang: cmake -DCMAKE_CXX_COMPILER=clang++ -DHEXSWARM_FUZZ=ON")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
  foreach(floor IN LISTS hexswarm_floors)
    if(NOT floor MATCHES "render|usecases")
      add_subdirectory(${floor})
    endif()
  endforeach()
  add_subdirectory(tests/fuzz)
  return()
endif()

foreach(floor IN LISTS hexswarm_floors)
  add_subdirectory(${floor})
endforeach()
add_subdirectory(sim/app)
# Not under the sanitizers: an extension built with ASan loads only into an interpreter started with
# libasan preloaded, which is not what users run; the C++ under it is tested there by the C++ suites.
if(NOT HEXSWARM_SANITIZE)
  add_subdirectory(python)
endif()

include(cmake/layers.cmake)

if(PROJECT_IS_TOP_LEVEL)
  enable_testing()
  add_subdirectory(tests)
  if(HEXSWARM_BENCH)
    add_subdirectory(bench)
  endif()
endif()
