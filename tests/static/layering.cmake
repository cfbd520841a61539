# static.layering: the library's directories form layers, and a header
# includes only its own directory's headers and those of lower layers, so
# no two directories include each other (docs/design.md §1):
#
#   core < components < control, io < parts < powertrains < thesis, vehicle
#
# (control and io, and thesis and vehicle, are peers: neither includes the
# other). The thesis's hand-written layouts (include/hevsim/thesis/) are
# included only by the thesis examples, the tests and the benchmarks, never
# by the command line, the Python module or the fuzz targets. And the core
# names no component: no "motor", "mg1", "mg2", "cvt", "planetary",
# "engine" or "split" in core/ (a component's events and lines are its
# part's, declared with the part; the core's ledger has roles: fuel
# converter, machines, generators).
#
# Usage: cmake -D SOURCE_DIR=<repository> -P layering.cmake
if(NOT SOURCE_DIR)
  message(FATAL_ERROR "layering.cmake: set SOURCE_DIR")
endif()

set(layer_core 0)
set(layer_components 1)
set(layer_control 2)
set(layer_io 2)
set(layer_parts 3)
set(layer_powertrains 4)
set(layer_thesis 5)
set(layer_vehicle 5)

set(problems "")
set(checked 0)
file(GLOB_RECURSE headers RELATIVE "${SOURCE_DIR}/include/hevsim" "${SOURCE_DIR}/include/hevsim/*/*.hpp")
foreach(header IN LISTS headers)
  string(REGEX MATCH "^[a-z_]+" dir "${header}")
  if(NOT DEFINED layer_${dir})
    string(APPEND problems "\n  include/hevsim/${header}: directory '${dir}' has no layer in tests/static/layering.cmake")
    continue()
  endif()
  file(STRINGS "${SOURCE_DIR}/include/hevsim/${header}" includes REGEX "^#include <hevsim/[a-z_]+/")
  foreach(line IN LISTS includes)
    string(REGEX REPLACE "^#include <hevsim/([a-z_]+)/.*" "\\1" target "${line}")
    math(EXPR checked "${checked} + 1")
    if(NOT DEFINED layer_${target})
      string(APPEND problems "\n  include/hevsim/${header}: includes unknown directory '${target}' (${line})")
    elseif(NOT target STREQUAL dir AND NOT layer_${target} LESS layer_${dir})
      string(APPEND problems "\n  include/hevsim/${header} (layer ${layer_${dir}}, ${dir}/) includes ${target}/ "
                             "(layer ${layer_${target}}): ${line}")
    endif()
  endforeach()
endforeach()

# The thesis corner: no front end and no fuzz target reaches it.
foreach(front IN ITEMS apps python fuzz)
  file(GLOB_RECURSE sources "${SOURCE_DIR}/${front}/*.cpp" "${SOURCE_DIR}/${front}/*.hpp")
  foreach(source IN LISTS sources)
    file(STRINGS "${source}" hits REGEX "#include <hevsim/thesis")
    if(hits)
      file(RELATIVE_PATH rel "${SOURCE_DIR}" "${source}")
      string(APPEND problems "\n  ${rel}: includes the thesis's layouts (${hits})")
    endif()
  endforeach()
endforeach()

# The core names no component.
file(GLOB core_headers "${SOURCE_DIR}/include/hevsim/core/*.hpp")
foreach(header IN LISTS core_headers)
  file(READ "${header}" text)
  string(TOLOWER "${text}" lower)
  string(REGEX MATCHALL "[^\n]*(motor|mg1|mg2|cvt|planetary|engine|split)[^\n]*" hits "${lower}")
  if(hits)
    file(RELATIVE_PATH rel "${SOURCE_DIR}" "${header}")
    string(REPLACE ";" "," hits "${hits}")
    string(APPEND problems "\n  ${rel} names a component: ${hits}")
  endif()
endforeach()

if(checked EQUAL 0)
  message(FATAL_ERROR "layering.cmake: no includes found under ${SOURCE_DIR}/include/hevsim")
endif()
if(problems)
  message(FATAL_ERROR "layering: ${problems}")
endif()
message(STATUS "layering: ${checked} includes of library headers keep the layers")
