cmake_minimum_required(VERSION 3.25)
project(hevsim VERSION 0.1.0 LANGUAGES CXX)

option(HEVSIM_BUILD_TESTS "Build the hevsim tests" ${PROJECT_IS_TOP_LEVEL})
option(HEVSIM_BUILD_EXAMPLES "Build the hevsim examples" ${PROJECT_IS_TOP_LEVEL})
option(HEVSIM_BUILD_BENCH "Build the hevsim benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(HEVSIM_BUILD_CLI "Build and install the hevsim command line (needs CLI11)" ${PROJECT_IS_TOP_LEVEL})
option(HEVSIM_HEADER_CHECK "With the tests, compile every public header on its own" ON)
option(HEVSIM_BUILD_FUZZ "Build the libFuzzer targets for the loaders (clang only)" OFF)
option(HEVSIM_BUILD_PYTHON "Build the Python module hevsim (needs pybind11 and Python 3)" OFF)
option(HEVSIM_TEST_PCH "Precompile doctest and the external headers for the test executable" ON)
option(HEVSIM_WERROR "Treat warnings as errors in hevsim's own tests, examples and benchmarks" OFF)

# Default to an optimised build when hevsim is the main project and nothing was chosen.
get_property(hevsim_multi_config GLOBAL PROPERTY GENERATOR_IS_MULTI_CONFIG)
if(PROJECT_IS_TOP_LEVEL AND NOT hevsim_multi_config AND NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
  set_property(CACHE CMAKE_BUILD_TYPE PROPERTY STRINGS Debug Release RelWithDebInfo MinSizeRel)
endif()

# hevsim's own targets use standard C++ (-std=c++20, not gnu++20).
set(CMAKE_CXX_EXTENSIONS OFF)

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(Threads REQUIRED)  # hevsim::run_sweep

# ---------------------------------------------------------------------------
# The library: header-only, exported as hevsim::hevsim.
# ---------------------------------------------------------------------------
add_library(hevsim INTERFACE)
add_library(hevsim::hevsim ALIAS hevsim)
target_include_directories(hevsim INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(hevsim INTERFACE cxx_std_20)
target_link_libraries(hevsim INTERFACE
  Eigen3::Eigen Boost::headers nlohmann_json::nlohmann_json Threads::Threads)

# ---------------------------------------------------------------------------
# Settings for hevsim's own programs only (never exported).
# ---------------------------------------------------------------------------
add_library(hevsim_warnings INTERFACE)
if(MSVC)
  target_compile_options(hevsim_warnings INTERFACE /W4 $<$<BOOL:${HEVSIM_WERROR}>:/WX>)
else()
  target_compile_options(hevsim_warnings INTERFACE
    -Wall -Wextra -Wpedantic $<$<BOOL:${HEVSIM_WERROR}>:-Werror>)
endif()

# Where tests, examples and benchmarks find data/, independent of the working directory.
set(HEVSIM_SOURCE_DATA_DIR "${PROJECT_SOURCE_DIR}/data")

# hevsim_add_program(<target>): link the library and the internal settings, and pass
# HEVSIM_DATA_DIR="<source>/data".
function(hevsim_add_program target)
  target_link_libraries(${target} PRIVATE hevsim::hevsim hevsim_warnings)
  target_compile_definitions(${target} PRIVATE HEVSIM_DATA_DIR="${HEVSIM_SOURCE_DATA_DIR}")
endfunction()

# ---------------------------------------------------------------------------
# Install and package export.
# ---------------------------------------------------------------------------
set(HEVSIM_INSTALL_CMAKEDIR "${CMAKE_INSTALL_LIBDIR}/cmake/hevsim")
set(HEVSIM_INSTALL_DATADIR "${CMAKE_INSTALL_DATADIR}/hevsim")

install(DIRECTORY include/hevsim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY data/ DESTINATION ${HEVSIM_INSTALL_DATADIR})
install(TARGETS hevsim EXPORT hevsimTargets)
install(EXPORT hevsimTargets
  NAMESPACE hevsim::
  DESTINATION ${HEVSIM_INSTALL_CMAKEDIR})

configure_package_config_file(cmake/hevsimConfig.cmake.in
  "${PROJECT_BINARY_DIR}/hevsimConfig.cmake"
  INSTALL_DESTINATION ${HEVSIM_INSTALL_CMAKEDIR}
  PATH_VARS HEVSIM_INSTALL_DATADIR)
write_basic_package_version_file("${PROJECT_BINARY_DIR}/hevsimConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion
  ARCH_INDEPENDENT)
install(FILES
  "${PROJECT_BINARY_DIR}/hevsimConfig.cmake"
  "${PROJECT_BINARY_DIR}/hevsimConfigVersion.cmake"
  DESTINATION ${HEVSIM_INSTALL_CMAKEDIR})

# ---------------------------------------------------------------------------
# Tests, examples, benchmarks.
# ---------------------------------------------------------------------------
if(HEVSIM_BUILD_TESTS OR HEVSIM_BUILD_EXAMPLES)
  enable_testing()
endif()

if(HEVSIM_BUILD_TESTS)
  if(HEVSIM_HEADER_CHECK)
    include(cmake/HevsimHeaderCheck.cmake)
  endif()
  add_subdirectory(tests)
endif()
if(HEVSIM_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(HEVSIM_BUILD_CLI)
  add_subdirectory(apps/cli)
endif()
if(HEVSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
if(HEVSIM_BUILD_FUZZ)
  add_subdirectory(fuzz)
endif()
if(HEVSIM_BUILD_PYTHON)
  enable_testing()  # python.pytest, also without the C++ tests
  add_subdirectory(python)
endif()
