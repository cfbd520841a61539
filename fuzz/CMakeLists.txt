# libFuzzer targets for the loaders (clang only), built with
# -DHEVSIM_BUILD_FUZZ=ON; scripts/sanitize builds and runs them. Each target
# is instrumented for libFuzzer and, unless the build already sets them,
# AddressSanitizer and UndefinedBehaviorSanitizer.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "HEVSIM_BUILD_FUZZ needs clang++ (libFuzzer); CMAKE_CXX_COMPILER is ${CMAKE_CXX_COMPILER_ID}")
endif()

set(hevsim_fuzz_flags -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)

foreach(name IN ITEMS cycle engine_map motor_map cvt_map battery test_cars vehicle)
  add_executable(fuzz_${name} fuzz_${name}.cpp)
  hevsim_add_program(fuzz_${name})
  target_compile_options(fuzz_${name} PRIVATE ${hevsim_fuzz_flags})
  target_link_options(fuzz_${name} PRIVATE ${hevsim_fuzz_flags})
endforeach()

# The command line's argument handling: hevsim_cli::parse (apps/cli/app.cpp)
# on the fuzzer's arguments.
include(${PROJECT_SOURCE_DIR}/cmake/HevsimCli11.cmake)
if(NOT HEVSIM_CLI11)
  # scripts/deps installs it: a fuzz target is never left out silently.
  message(FATAL_ERROR "fuzz_cli needs CLI11 (Debian libcli11-dev; scripts/deps installs it)")
endif()
add_executable(fuzz_cli fuzz_cli.cpp ${PROJECT_SOURCE_DIR}/apps/cli/app.cpp)
hevsim_add_program(fuzz_cli)
target_link_libraries(fuzz_cli PRIVATE ${HEVSIM_CLI11})
target_compile_options(fuzz_cli PRIVATE ${hevsim_fuzz_flags})
target_link_options(fuzz_cli PRIVATE ${hevsim_fuzz_flags})
