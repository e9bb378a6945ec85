# Writes raytrace_version.h: the project's version and, when built from a git checkout of this very
# tree, `git describe` (a tarball, or a tarball unpacked inside another repository, has none).
# Rewritten only when the text changes (file(CONFIGURE)), so that nothing rebuilds needlessly.
# Run at every build:
# cmake -DSOURCE_DIR=... -DVERSION=... -DOUTPUT=... -P version.cmake
set(described "")
find_program(GIT git)
if(GIT)
  execute_process(COMMAND ${GIT} -C ${SOURCE_DIR} rev-parse --show-toplevel
                  OUTPUT_VARIABLE top OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET
                  RESULT_VARIABLE failed)
  file(REAL_PATH "${SOURCE_DIR}" source)
  if(NOT failed AND NOT top STREQUAL "")
    file(REAL_PATH "${top}" top)
  endif()
  if(NOT failed AND top STREQUAL source)
    execute_process(COMMAND ${GIT} -C ${SOURCE_DIR} describe --tags --always --dirty
                    OUTPUT_VARIABLE described OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
  endif()
endif()
set(text "// Written by cmake/version.cmake at build time.
#pragma once
namespace rt {
inline constexpr const char* programVersion = \"${VERSION}\";
inline constexpr const char* gitDescription = \"${described}\";  // empty: not built from git
}
")
file(CONFIGURE OUTPUT ${OUTPUT} CONTENT "${text}" @ONLY)  # writes only a changed text
