// The `bipednav` program as a function, so tests can run it in-process: parses the command line,
// dispatches to the chosen subcommand, and maps every usage error to exit status 2.
#pragma once

#include <ostream>

namespace bipednav::cli {

/// Runs `bipednav` with the given arguments (argv[0] is the program name). Help and version go
/// to `out`; usage errors to `err` with exit status kExitBadInput. Never throws.
int RunCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err);

}  // namespace bipednav::cli
