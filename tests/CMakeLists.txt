find_package(doctest REQUIRED)
include(doctest)

# One executable from tests/main.cpp and every tests/**/*_test.cpp.
file(GLOB_RECURSE hevsim_test_sources CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")
list(SORT hevsim_test_sources)

add_executable(hevsim_tests main.cpp ${hevsim_test_sources})
target_link_libraries(hevsim_tests PRIVATE doctest::doctest)
# Lets tests write #include "support/....hpp".
target_include_directories(hevsim_tests PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
hevsim_add_program(hevsim_tests)

# Every doctest TEST_CASE becomes its own CTest test (discovered after each build).
doctest_discover_tests(hevsim_tests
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
