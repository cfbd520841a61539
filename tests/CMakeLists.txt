find_package(doctest REQUIRED)
include(doctest)

# One executable from tests/main.cpp and every tests/**/*_test.cpp.
file(GLOB_RECURSE hevsim_test_sources CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
list(SORT hevsim_test_sources)
# allocation_test.cpp replaces the global operator new: it is its own executable (below).
list(FILTER hevsim_test_sources EXCLUDE REGEX "/core/allocation_test\\.cpp$")

add_executable(hevsim_tests main.cpp ${hevsim_test_sources})
target_link_libraries(hevsim_tests PRIVATE doctest::doctest)
# Lets tests write #include "support/....hpp", and #include "vehicles/....hpp" for the
# example vehicles that are compositions of parts (examples/vehicles/architectures.hpp).
target_include_directories(hevsim_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/examples")
hevsim_add_program(hevsim_tests)
# doctest and the external libraries parsed once for all the test files
# instead of in each. Not the library itself: a header of all of hevsim
# (290 MB precompiled) costs a light test file more to load than it saves
# (docs/performance.md, "Compile time"). main.cpp defines doctest's
# implementation before including it, so it is compiled without.
if(HEVSIM_TEST_PCH)
  target_precompile_headers(hevsim_tests PRIVATE <doctest/doctest.h> <Eigen/Core> <boost/hana.hpp>
                            <nlohmann/json.hpp> <functional> <optional> <string> <vector>)
  set_source_files_properties(main.cpp TARGET_DIRECTORY hevsim_tests PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
endif()
# tests/data: bad-input corpus and other test-only files.
target_compile_definitions(hevsim_tests PRIVATE
  HEVSIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# doctest_discover_tests writes each name inside a CMake bracket argument and a
# semicolon list: a name whose [ and ] do not pair (e.g. "(0, 1]") breaks the
# generated add_test call for that name and every name after it, and a name
# with a ";" is cut there into two tests that both pass without running
# anything (the filter of the first matches no case). Say which one at
# configure time instead.
foreach(source IN LISTS hevsim_test_sources ITEMS "${CMAKE_CURRENT_SOURCE_DIR}/core/allocation_test.cpp")
  # Read raw, the ";" made harmless first: CMake would split the text at it like any list.
  file(READ "${source}" text)
  string(REPLACE ";" "<semicolon>" text "${text}")
  string(REGEX MATCH "TEST_CASE\\(\"[^\"\n]*<semicolon>[^\"\n]*\"" cut "${text}")
  if(cut)
    string(REPLACE "<semicolon>" "';'" cut "${cut}")
    message(FATAL_ERROR "${source}: a test name with a ';' is cut there by CTest discovery: ${cut}")
  endif()
  file(STRINGS "${source}" cases REGEX "TEST_CASE\\(\"")
  foreach(line IN LISTS cases)
    string(REGEX REPLACE "[^[]" "" opening "${line}")
    string(REGEX REPLACE "[^]]" "" closing "${line}")
    string(LENGTH "${opening}" n_open)
    string(LENGTH "${closing}" n_close)
    if(NOT n_open EQUAL n_close)
      message(FATAL_ERROR "${source}: a test name with unpaired [ or ] breaks CTest discovery: ${line}")
    endif()
  endforeach()
endforeach()

# Every doctest TEST_CASE becomes its own CTest test (discovered after each build).
doctest_discover_tests(hevsim_tests
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
  PROPERTIES TIMEOUT 300)

# The allocation test: a counting global operator new, so kept out of hevsim_tests. It runs
# the example vehicles as bench/thesis_vehicles.hpp lists them (the thesis layouts and the compositions).
add_executable(hevsim_allocation_tests main.cpp core/allocation_test.cpp)
target_link_libraries(hevsim_allocation_tests PRIVATE doctest::doctest)
target_include_directories(hevsim_allocation_tests PRIVATE "${PROJECT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/examples")
hevsim_add_program(hevsim_allocation_tests)
doctest_discover_tests(hevsim_allocation_tests
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
  PROPERTIES TIMEOUT 300)

# static.layering: the include directories' layers (no directory cycles, the thesis's
# layouts out of the front ends); see the script's header.
add_test(NAME static.layering
  COMMAND "${CMAKE_COMMAND}" -D "SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/static/layering.cmake")
set_tests_properties(static.layering PROPERTIES TIMEOUT 60)

# install.find_package: install this build tree into a temporary prefix and build and
# run a small consumer project against it with find_package(hevsim).
add_test(NAME install.find_package
  COMMAND "${CMAKE_COMMAND}"
    -D "HEVSIM_BUILD_DIR=${PROJECT_BINARY_DIR}"
    -D "WORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_test"
    -D "CONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install/consumer"
    -D "CMAKE_GENERATOR=${CMAKE_GENERATOR}"
    -D "CXX_COMPILER=${CMAKE_CXX_COMPILER}"
    -D "CONFIG=$<CONFIG>"
    -P "${CMAKE_CURRENT_SOURCE_DIR}/install/run_install_test.cmake")
# RESOURCE_LOCK: cli.installed and python.pytest install the same build tree
# (its install_manifest.txt), so no two of them run at once under ctest -j.
set_tests_properties(install.find_package PROPERTIES TIMEOUT 600 RESOURCE_LOCK hevsim_install_tree)

# ---------------------------------------------------------------------------
# Compile-fail tests (tests/compile_fail/): each <case>_ko.cpp misuses the parts API
# and must fail to compile with the diagnostic that names the problem (the regular
# expression below, matched against the compiler's output); its twin <case>_ok.cpp,
# the same code done right, must compile. Run by the compiler the build uses
# (g++, and clang++ in scripts/sanitize), -fsyntax-only: no build step.
# ---------------------------------------------------------------------------
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
  separate_arguments(hevsim_cf_user_flags NATIVE_COMMAND "${CMAKE_CXX_FLAGS}")
  set(hevsim_cf_dir "${CMAKE_CURRENT_SOURCE_DIR}/compile_fail")
  # hevsim_compile_fail(<case> <regex>): tests compile_fail.<case> and compile_ok.<case>.
  function(hevsim_compile_fail case regex)
    foreach(kind IN ITEMS ko ok)
      if(kind STREQUAL "ko")
        set(test "compile_fail.${case}")
        set(expect FAIL)
        set(flags ${CMAKE_CXX20_STANDARD_COMPILE_OPTION} ${hevsim_cf_user_flags})
      else()
        set(test "compile_ok.${case}")
        set(expect OK)
        # The twin that compiles does so cleanly, as the project's own code must.
        set(flags ${CMAKE_CXX20_STANDARD_COMPILE_OPTION} ${hevsim_cf_user_flags}
          "$<TARGET_PROPERTY:hevsim_warnings,INTERFACE_COMPILE_OPTIONS>")
      endif()
      add_test(NAME "${test}"
        COMMAND "${CMAKE_COMMAND}"
          -D "CXX=${CMAKE_CXX_COMPILER}"
          -D "SOURCE=${hevsim_cf_dir}/${case}_${kind}.cpp"
          -D "EXPECT=${expect}"
          -D "PROJECT_INCLUDE=${PROJECT_SOURCE_DIR}/include"
          -D "INCLUDES=$<TARGET_PROPERTY:hevsim,INTERFACE_INCLUDE_DIRECTORIES>"
          -D "IMPLICIT_INCLUDES=${CMAKE_CXX_IMPLICIT_INCLUDE_DIRECTORIES}"
          -D "DEFINITIONS=$<TARGET_PROPERTY:hevsim,INTERFACE_COMPILE_DEFINITIONS>"
          -D "FLAGS=${flags}"
          -P "${hevsim_cf_dir}/compile_check.cmake")
      set_tests_properties("${test}" PROPERTIES LABELS compile TIMEOUT 300)
      if(kind STREQUAL "ko")
        # Passes only on this output, whatever the exit code; compile_check.cmake never
        # prints it, so it must come from the compiler. "static_assert failed" (clang <= 15)
        # or "static assertion failed" (g++, clang >= 16), then the assertion's text.
        set_tests_properties("${test}" PROPERTIES
          PASS_REGULAR_EXPRESSION "static.assert(ion)? failed.*${regex}")
      endif()
    endforeach()
  endfunction()

  hevsim_compile_fail(part_missing_member "every part of the chain must be a ShaftPart")
  hevsim_compile_fail(ports_do_not_connect "every bus part must be a BusLoad")
  hevsim_compile_fail(controller_wrong_shape "the controller must model EnergyManager")
  hevsim_compile_fail(source_name "no source of this name in the composition")
endif()
