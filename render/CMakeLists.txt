add_library(hexswarm_render src/osmesa_canvas.cpp src/png.cpp src/scene.cpp src/chart.cpp)
add_library(hexswarm::render ALIAS hexswarm_render)
target_include_directories(hexswarm_render PUBLIC include)
target_link_libraries(hexswarm_render
  PUBLIC hexswarm::model
  PRIVATE PNG::PNG ${CMAKE_DL_LIBS} hexswarm_warnings)
# OSMesa's headers at build time, its library by dlopen at the first canvas (osmesa_canvas.cpp says why):
# by its soname (libOSMesa.so.8), which the runtime package provides.
target_include_directories(hexswarm_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
find_library(HEXSWARM_OSMESA_PATH NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS} REQUIRED)
file(REAL_PATH "${HEXSWARM_OSMESA_PATH}" osmesa_file)
get_filename_component(osmesa_file "${osmesa_file}" NAME)
string(REGEX MATCH "^lib[A-Za-z]+\\.so\\.[0-9]+" osmesa_soname "${osmesa_file}")
if(NOT osmesa_soname)
  message(FATAL_ERROR "cannot tell OSMesa's soname from ${osmesa_file}")
endif()
target_compile_definitions(hexswarm_render PRIVATE HEXSWARM_OSMESA_LIBRARY="${osmesa_soname}")
# stb headers live in /usr/include/stb; they are third-party code, so their warnings are not ours.
target_include_directories(hexswarm_render SYSTEM PRIVATE ${STB_INCLUDE_DIRS})
