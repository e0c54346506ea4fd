# The replay viewer's files, built into the library as bytes (embed_assets.cmake).
set(viewer_files "${CMAKE_CURRENT_SOURCE_DIR}/viewer/index.html" "${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.css"
                 "${CMAKE_CURRENT_SOURCE_DIR}/viewer/viewer.js")
set(viewer_assets_cpp "${CMAKE_CURRENT_BINARY_DIR}/viewer_assets.cpp")
string(REPLACE ";" "\\;" viewer_files_arg "${viewer_files}")
add_custom_command(OUTPUT "${viewer_assets_cpp}"
                   COMMAND "${CMAKE_COMMAND}" "-DFILES=${viewer_files_arg}" "-DOUT=${viewer_assets_cpp}"
                           -P "${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake"
                   DEPENDS ${viewer_files} "${CMAKE_CURRENT_SOURCE_DIR}/embed_assets.cmake"
                   COMMENT "Embedding the viewer's files")
add_library(hexswarm_render src/osmesa_canvas.cpp src/png.cpp src/scene.cpp src/chart.cpp src/viewer.cpp
            "${viewer_assets_cpp}")
add_library(hexswarm::render ALIAS hexswarm_render)
set_target_properties(hexswarm_render PROPERTIES HEXSWARM_FLOOR
  "frames and charts from a Frame and plain series, PNG files, the replay viewer's files")
target_include_directories(hexswarm_render PUBLIC include)
target_link_libraries(hexswarm_render
  PUBLIC hexswarm::api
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
