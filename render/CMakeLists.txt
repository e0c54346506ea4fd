add_library(hexswarm_render src/osmesa_canvas.cpp src/png.cpp src/scene.cpp src/chart.cpp)
add_library(hexswarm::render ALIAS hexswarm_render)
target_include_directories(hexswarm_render PUBLIC include)
target_link_libraries(hexswarm_render
  PUBLIC hexswarm::model
  PRIVATE PkgConfig::OSMESA PNG::PNG hexswarm_warnings)
# stb headers live in /usr/include/stb; they are third-party code, so their warnings are not ours.
target_include_directories(hexswarm_render SYSTEM PRIVATE ${STB_INCLUDE_DIRS})
