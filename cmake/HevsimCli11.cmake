# CLI11 (Debian libcli11-dev) for the command line and its fuzz target:
# through its package config, or, for a header-only install without one, by
# its header. Sets HEVSIM_CLI11 to the target to link, or to "" if CLI11 is
# not found (the caller says what that means for it).
find_package(CLI11 CONFIG QUIET)
if(TARGET CLI11::CLI11)
  set(HEVSIM_CLI11 CLI11::CLI11)
else()
  find_path(HEVSIM_CLI11_INCLUDE_DIR CLI/CLI.hpp)
  if(HEVSIM_CLI11_INCLUDE_DIR)
    if(NOT TARGET hevsim_cli11)
      add_library(hevsim_cli11 INTERFACE)
      target_include_directories(hevsim_cli11 SYSTEM INTERFACE "${HEVSIM_CLI11_INCLUDE_DIR}")
    endif()
    set(HEVSIM_CLI11 hevsim_cli11)
  else()
    set(HEVSIM_CLI11 "")
  endif()
endif()
