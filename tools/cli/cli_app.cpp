#include "tools/cli/cli_app.hpp"

#include <exception>
#include <string>

#include "tools/cli/build_info.hpp"
#include "tools/cli/command.hpp"

namespace bipednav::cli {

const std::vector<CommandRegistrar>& BuiltinCommands() {
  static const std::vector<CommandRegistrar> kCommands = {&AddRunCommand, &AddCheckCommand, &AddConfigCommand,
                                                             &AddInfoCommand};
  return kCommands;
}

namespace {

constexpr const char* kUsageHint =
    "Run 'bipednav --help' or 'bipednav SUBCOMMAND --help' for usage.";

}  // namespace

int RunCli(int argc, const char* const* argv, std::ostream& out, std::ostream& err) {
  try {
    CLI::App app(
        "bipednav: simulation-in-the-loop testbed for bipedal navigation (Digit in MuJoCo, "
        "the navigation pipeline of Donca, Beokhaimook and Hereid).",
        "bipednav");
    app.set_version_flag("--version", VersionLine(), "Print the program version and git revision, and exit");
    app.require_subcommand(1);
    app.footer(
        "Exit status: 0 success; 1 the run ended in collision, timeout or navigation failure; "
        "2 bad input or usage.\nScenario files: docs/scenario-format.md and scenarios/; every option: docs/cli.md.");
    const CommandIo io{out, err};
    std::vector<Command> commands;
    for (CommandRegistrar add : BuiltinCommands()) commands.push_back(add(app, io));

    // A first argument that is neither an option nor a subcommand: say so plainly.
    if (argc > 1 && argv[1][0] != '-') {
      const std::string first = argv[1];
      bool known = false;
      std::string names;
      for (const Command& c : commands) {
        known = known || c.app->check_name(first);
        names += (names.empty() ? "" : ", ") + c.app->get_name();
      }
      if (!known) {
        err << "bipednav: unknown subcommand '" << first << "' (available: " << names << ")\n"
            << kUsageHint << "\n";
        return kExitBadInput;
      }
    }

    try {
      app.parse(argc, argv);
    } catch (const CLI::Success& e) {  // --help, --help-all, --version
      return app.exit(e, out, err) == 0 ? kExitSuccess : kExitBadInput;
    } catch (const CLI::ParseError& e) {
      err << "bipednav: " << e.what() << "\n";
      // CLI11 reports a missing requirement before arguments it did not recognise: name them.
      if (dynamic_cast<const CLI::ExtrasError*>(&e) == nullptr) {
        std::string extras;
        for (const std::string& arg : app.remaining(true)) extras += " " + arg;
        if (!extras.empty()) err << "bipednav: unexpected arguments:" << extras << "\n";
      }
      err << kUsageHint << "\n";
      return kExitBadInput;
    }
    for (const Command& c : commands) {
      if (c.app->parsed()) return c.run();
    }
    err << "bipednav: a subcommand is required\n" << kUsageHint << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    err << "bipednav: error: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace bipednav::cli
