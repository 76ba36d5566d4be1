// The `bipednav` program (DESIGN.md §3.2). All logic lives in the bipednav_cli library.
#include <iostream>

#include "tools/cli/cli_app.hpp"

int main(int argc, char** argv) { return bipednav::cli::RunCli(argc, argv, std::cout, std::cerr); }
