// hevsim: the command line (app.hpp, app.cpp; docs/cli.md).
#include "app.hpp"

int main(int argc, char** argv) { return hevsim_cli::run_program(argc, argv); }
