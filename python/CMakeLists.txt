# The Python package hexswarm: python/hexswarm/ (Python) and its extension hexswarm._core (pybind11),
# assembled in build/python/hexswarm so that PYTHONPATH=build/python finds it (docs/python.md).
# Debian's python3 and its python3-numpy and python3-pandas: an interpreter of another installation
# (pyenv's, a venv's) would not see Debian's packages.
# NO_EXTRAS: no link-time optimisation and no strip (the libraries are optimised already; LTO doubles
# the link time).
pybind11_add_module(hexswarm_python MODULE NO_EXTRAS src/module.cpp)
set_target_properties(hexswarm_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY
                      "${PROJECT_BINARY_DIR}/python/hexswarm")
target_link_libraries(hexswarm_python PRIVATE hexswarm::behaviors hexswarm::usecases
                      hexswarm_warnings)
# The package's Python files beside the extension, copied whenever they change.
file(GLOB python_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/hexswarm/*.py")
foreach(source IN LISTS python_sources)
  get_filename_component(name "${source}" NAME)
  add_custom_command(OUTPUT "${PROJECT_BINARY_DIR}/python/hexswarm/${name}"
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different "${source}" "${PROJECT_BINARY_DIR}/python/hexswarm/${name}"
                     DEPENDS "${source}")
  list(APPEND python_copies "${PROJECT_BINARY_DIR}/python/hexswarm/${name}")
endforeach()
add_custom_target(hexswarm_python_files ALL DEPENDS ${python_copies})
add_dependencies(hexswarm_python hexswarm_python_files)
