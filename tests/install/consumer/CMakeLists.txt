# A minimal project that uses an installed hevsim through find_package.
cmake_minimum_required(VERSION 3.25)
project(hevsim_consumer LANGUAGES CXX)

find_package(hevsim 0.1 REQUIRED)

# The package also installs data/; hevsimConfig.cmake sets hevsim_DATA_DIR.
if(NOT EXISTS "${hevsim_DATA_DIR}/cycles/udds.csv")
  message(FATAL_ERROR "installed data not found under hevsim_DATA_DIR='${hevsim_DATA_DIR}'")
endif()

add_executable(hevsim_consumer main.cpp)
target_link_libraries(hevsim_consumer PRIVATE hevsim::hevsim)
target_compile_definitions(hevsim_consumer PRIVATE HEVSIM_CONSUMER_DATA="${hevsim_DATA_DIR}")
