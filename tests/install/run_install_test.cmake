# Run with cmake -P. Installs the hevsim build tree HEVSIM_BUILD_DIR into a fresh prefix
# under WORK_DIR, then configures, builds and runs the consumer project
# CONSUMER_SOURCE_DIR against that prefix. Fails on the first step that fails.
#
# Inputs: HEVSIM_BUILD_DIR, WORK_DIR, CONSUMER_SOURCE_DIR, CMAKE_GENERATOR,
#         CXX_COMPILER, CONFIG (may be empty).

foreach(var HEVSIM_BUILD_DIR WORK_DIR CONSUMER_SOURCE_DIR CMAKE_GENERATOR CXX_COMPILER)
  if(NOT DEFINED ${var} OR "${${var}}" STREQUAL "")
    message(FATAL_ERROR "run_install_test.cmake: ${var} is not set")
  endif()
endforeach()
if("${CONFIG}" STREQUAL "")
  set(CONFIG Release)
endif()

set(prefix "${WORK_DIR}/prefix")
set(consumer_build "${WORK_DIR}/consumer-build")
file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")

function(run_step what)
  message(STATUS "install test: ${what}")
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "install test: '${what}' failed (${rc})")
  endif()
endfunction()

run_step("install into ${prefix}"
  "${CMAKE_COMMAND}" --install "${HEVSIM_BUILD_DIR}" --prefix "${prefix}" --config "${CONFIG}")
run_step("configure consumer"
  "${CMAKE_COMMAND}" -S "${CONSUMER_SOURCE_DIR}" -B "${consumer_build}"
  -G "${CMAKE_GENERATOR}"
  "-DCMAKE_CXX_COMPILER=${CXX_COMPILER}"
  "-DCMAKE_BUILD_TYPE=${CONFIG}"
  "-DCMAKE_PREFIX_PATH=${prefix}")
run_step("build consumer"
  "${CMAKE_COMMAND}" --build "${consumer_build}" --config "${CONFIG}")

find_program(consumer_exe hevsim_consumer
  PATHS "${consumer_build}" "${consumer_build}/${CONFIG}" NO_DEFAULT_PATH REQUIRED)
run_step("run consumer" "${consumer_exe}")
