# One executable per examples/*.cpp, named after the file. examples/vehicles/ and
# examples/common/ hold headers only and are reached through the examples/ include path.
# Each example is also a CTest test, example.<name>, that runs "<name> --check".
file(GLOB hevsim_example_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
list(SORT hevsim_example_sources)

foreach(source IN LISTS hevsim_example_sources)
  get_filename_component(name "${source}" NAME_WE)
  add_executable(${name} "${source}")
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  hevsim_add_program(${name})

  add_test(NAME example.${name} COMMAND ${name} --check
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}")
  set_tests_properties(example.${name} PROPERTIES TIMEOUT 600)
endforeach()
