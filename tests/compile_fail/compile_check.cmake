# One compile check of tests/compile_fail/ (see the compile_fail block at the end of
# tests/CMakeLists.txt): compiles SOURCE with -fsyntax-only and prints the compiler's
# diagnostics.
#
#   cmake -D CXX=<compiler> -D SOURCE=<file.cpp> -D EXPECT=FAIL|OK
#         -D PROJECT_INCLUDE=<hevsim's include dir>
#         -D INCLUDES=<include dirs, ;-list> -D IMPLICIT_INCLUDES=<the compiler's own, ;-list>
#         -D DEFINITIONS=<;-list> -D FLAGS=<;-list> -P compile_check.cmake
#
# EXPECT=OK: exits non-zero unless SOURCE compiles. EXPECT=FAIL: exits non-zero if it
# compiles; the test's PASS_REGULAR_EXPRESSION then checks that the diagnostics name the
# problem. This script never prints the expected message itself.
cmake_minimum_required(VERSION 3.25)

foreach(var CXX SOURCE EXPECT PROJECT_INCLUDE)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "compile_check: ${var} is not set")
  endif()
endforeach()

# The compiler's own include directories (e.g. /usr/include) are left out as CMake
# leaves them out: passing them again breaks libstdc++'s #include_next.
set(args "")
foreach(dir IN LISTS INCLUDES)
  if(dir STREQUAL "" OR dir IN_LIST IMPLICIT_INCLUDES)
    continue()
  endif()
  if(dir STREQUAL PROJECT_INCLUDE)
    list(APPEND args "-I${dir}")
  else()
    list(APPEND args "-isystem" "${dir}")  # as for imported targets (Eigen, Boost)
  endif()
endforeach()
list(REMOVE_DUPLICATES args)
foreach(def IN LISTS DEFINITIONS)
  if(NOT def STREQUAL "")
    list(APPEND args "-D${def}")
  endif()
endforeach()
foreach(flag IN LISTS FLAGS)
  if(NOT flag STREQUAL "")
    list(APPEND args "${flag}")
  endif()
endforeach()

# English, uncoloured diagnostics, whatever the environment.
set(ENV{LC_ALL} C)
execute_process(
  COMMAND "${CXX}" ${args} -fdiagnostics-color=never -fsyntax-only "${SOURCE}"
  RESULT_VARIABLE result
  OUTPUT_VARIABLE output
  ERROR_VARIABLE output)

string(REPLACE ";" " " shown "${CXX} ${args} -fdiagnostics-color=never -fsyntax-only ${SOURCE}")
message("compile_check: ${shown}\ncompile_check: exit ${result}\n${output}")

if(EXPECT STREQUAL "OK")
  if(NOT result EQUAL 0)
    message(FATAL_ERROR "compile_check: ${SOURCE} must compile and did not")
  endif()
elseif(EXPECT STREQUAL "FAIL")
  if(result EQUAL 0)
    message(FATAL_ERROR "compile_check: ${SOURCE} compiled and must not")
  endif()
else()
  message(FATAL_ERROR "compile_check: EXPECT must be OK or FAIL, is '${EXPECT}'")
endif()
