# Writes OUT (a C++ source) with the version `git describe` gives the source tree SOURCE_DIR, or
# FALLBACK outside a git checkout; rewrites it only when the version changed, so that a build after a
# commit relinks what reports the version and nothing else. Run at every build (sim/core/CMakeLists.txt).
execute_process(COMMAND git -C "${SOURCE_DIR}" describe --tags --always --dirty
                OUTPUT_VARIABLE version OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET RESULT_VARIABLE failed)
if(failed OR version STREQUAL "")
  set(version "${FALLBACK}")
endif()
set(text "// Made by cmake/version.cmake at build time.\n#include \"hexswarm/core/version.hpp\"\n\nconst char* hexswarm::version() { return \"${version}\"; }\n")
if(EXISTS "${OUT}")
  file(READ "${OUT}" old)
endif()
if(NOT old STREQUAL text)
  file(WRITE "${OUT}" "${text}")
endif()
