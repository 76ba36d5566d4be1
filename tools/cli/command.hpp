// The seam between the `bipednav` program and its subcommands (docs/cli.md).
//
// A subcommand is one source file with one registrar function: it adds its CLI11 sub-app (name,
// description, every option with its help text) to the top-level app and returns the action to
// run once the command line has been parsed. Options bind to state the action captures. To add a
// subcommand, write `Command AddXCommand(CLI::App&, const CommandIo&)` and list it in
// BuiltinCommands() (cli_app.cpp).
#pragma once

#include <CLI/CLI.hpp>

#include <functional>
#include <ostream>
#include <vector>

namespace bipednav::cli {

/// Process exit status (docs/cli.md).
inline constexpr int kExitSuccess = 0;
inline constexpr int kExitRunFailed = 1;  // collision, timeout or navigation failure
inline constexpr int kExitBadInput = 2;   // bad input or usage

/// Where a subcommand writes: results to `out`, diagnostics to `err`.
struct CommandIo {
  std::ostream& out;
  std::ostream& err;
};

/// A registered subcommand: its CLI11 sub-app and what to do when it was chosen.
struct Command {
  CLI::App* app = nullptr;
  std::function<int()> run;  // returns the exit status
};

using CommandRegistrar = Command (*)(CLI::App& parent, const CommandIo& io);

/// The subcommands of `bipednav`, in the order `--help` lists them.
const std::vector<CommandRegistrar>& BuiltinCommands();

/// `bipednav run SCENARIO.yaml [options]` (run_command.cpp).
Command AddRunCommand(CLI::App& parent, const CommandIo& io);

/// `bipednav config [SCENARIO.yaml]` (config_command.cpp).
Command AddConfigCommand(CLI::App& parent, const CommandIo& io);

/// `bipednav check FILE.yaml [FILE...]` (check_command.cpp).
Command AddCheckCommand(CLI::App& parent, const CommandIo& io);

/// `bipednav info [--data-dir]` (info_command.cpp).
Command AddInfoCommand(CLI::App& parent, const CommandIo& io);

}  // namespace bipednav::cli
