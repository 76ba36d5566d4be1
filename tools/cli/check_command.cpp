// `bipednav check FILE.yaml [FILE...]`: validates scenario files (docs/scenario-format.md)
// exactly as `run` does before its first step (scenario_setup.hpp: the file, its nav:/sensors: overrides,
// the world, sensors and navigator built and discarded) and prints a short summary of each
// world. Exit 0 when every file is valid, 2 otherwise (each problem on stderr as
// `FILE:LINE: KEY.PATH: what is wrong`).
#include <memory>
#include <string>
#include <vector>

#include "tools/cli/command.hpp"
#include "tools/cli/scenario_setup.hpp"
#include "tools/cli/scenario_summary.hpp"

namespace bipednav::cli {
namespace {

struct CheckOptions {
  std::vector<std::string> files;
  bool quiet = false;
};

int RunCheck(const CheckOptions& options, const CommandIo& io) {
  int failed = 0;
  for (const std::string& file : options.files) {
    Result<ScenarioSetup> setup = ValidateScenario(file);
    if (!setup) {
      io.err << setup.error() << "\n";
      ++failed;
      continue;
    }
    if (!options.quiet) io.out << file << ": OK\n" << FormatScenarioSummary(setup->scenario);
  }
  if (failed > 0) {
    io.err << "bipednav check: " << failed << " of " << options.files.size()
           << " scenario file(s) invalid\n";
    return kExitBadInput;
  }
  return kExitSuccess;
}

}  // namespace

Command AddCheckCommand(CLI::App& parent, const CommandIo& io) {
  auto options = std::make_shared<CheckOptions>();
  CLI::App* app = parent.add_subcommand(
      "check", "Validate scenario files strictly and print a short summary of each world");
  app->add_option("FILE.yaml", options->files,
                  "Scenario files to validate (YAML, docs/scenario-format.md); every problem is "
                  "reported as FILE:LINE: KEY: what is wrong")
      ->required()
      ->type_name("");
  app->add_flag("-q,--quiet", options->quiet,
                "Print nothing for valid files (errors still go to stderr)");
  app->footer("Exit status: 0 every file is valid; 2 a file is invalid or missing, or bad usage.");
  return Command{app, [options, io]() { return RunCheck(*options, io); }};
}

}  // namespace bipednav::cli
