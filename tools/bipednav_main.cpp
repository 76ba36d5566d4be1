// The `bipednav` program (docs/cli.md). All logic lives in the bipednav_cli library.
#include <iostream>

#include "tools/cli/cli_app.hpp"

int main(int argc, char** argv) { return bipednav::cli::RunCli(argc, argv, std::cout, std::cerr); }
