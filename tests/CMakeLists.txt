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
# Lets tests write #include "support/....hpp".
target_include_directories(hevsim_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
hevsim_add_program(hevsim_tests)
# tests/data: bad-input corpus and other test-only files.
target_compile_definitions(hevsim_tests PRIVATE
  HEVSIM_TEST_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")

# Every doctest TEST_CASE becomes its own CTest test (discovered after each build).
doctest_discover_tests(hevsim_tests
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
  PROPERTIES TIMEOUT 300)

# The allocation test: a counting global operator new, so kept out of hevsim_tests. It runs
# the example vehicles as bench/vehicles.hpp composes them.
add_executable(hevsim_allocation_tests main.cpp core/allocation_test.cpp)
target_link_libraries(hevsim_allocation_tests PRIVATE doctest::doctest)
target_include_directories(hevsim_allocation_tests PRIVATE "${PROJECT_SOURCE_DIR}" "${PROJECT_SOURCE_DIR}/examples")
hevsim_add_program(hevsim_allocation_tests)
doctest_discover_tests(hevsim_allocation_tests
  WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
  PROPERTIES TIMEOUT 300)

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
set_tests_properties(install.find_package PROPERTIES TIMEOUT 600)
