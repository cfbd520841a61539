# Header self-containment check.
#
# For every header under include/hevsim/ a source file is generated that includes only
# that header, twice (the second inclusion checks #pragma once). All of them are compiled
# into the object library hevsim_header_check, which is part of the default build, so a
# header that does not compile on its own breaks the build.

# Headers (relative to include/) that refuse direct inclusion; none at present.
set(HEVSIM_HEADER_CHECK_EXCLUDE "")

file(GLOB_RECURSE hevsim_public_headers CONFIGURE_DEPENDS
  RELATIVE "${PROJECT_SOURCE_DIR}/include"
  "${PROJECT_SOURCE_DIR}/include/hevsim/*.hpp")
list(REMOVE_ITEM hevsim_public_headers ${HEVSIM_HEADER_CHECK_EXCLUDE})
list(SORT hevsim_public_headers)

set(hevsim_header_check_sources "")
foreach(header IN LISTS hevsim_public_headers)
  string(REGEX REPLACE "\\.hpp$" ".cpp" source "${header}")
  set(source "${PROJECT_BINARY_DIR}/header_check/${source}")
  # file(CONFIGURE) rewrites the file only when its content changes.
  file(CONFIGURE OUTPUT "${source}"
    CONTENT "#include <${header}>\n#include <${header}>\n")
  list(APPEND hevsim_header_check_sources "${source}")
endforeach()

if(hevsim_header_check_sources)
  add_library(hevsim_header_check OBJECT ${hevsim_header_check_sources})
  target_link_libraries(hevsim_header_check PRIVATE hevsim::hevsim hevsim_warnings)
endif()
