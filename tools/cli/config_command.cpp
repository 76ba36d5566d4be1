// `bipednav config [SCENARIO.yaml]`: prints the effective parameters as YAML — the defaults, or
// a scenario's defaults with its `nav:` and `sensors:` overrides applied. Exit 0, or 2 on a
// scenario that `check` (the same validation, scenario_setup.hpp) refuses.
#include <memory>
#include <string>

#include "tools/cli/command.hpp"
#include "tools/cli/parameters.hpp"
#include "tools/cli/scenario_setup.hpp"

namespace bipednav::cli {

Command AddConfigCommand(CLI::App& parent, const CommandIo& io) {
  auto file = std::make_shared<std::string>();
  CLI::App* app = parent.add_subcommand("config", "Print the effective navigation and sensor parameters as YAML");
  app->add_option("SCENARIO.yaml", *file, "Apply this scenario's nav: and sensors: overrides to the defaults")->type_name("");
  app->footer("Every key printed may be overridden in a scenario's nav: or sensors: section.");
  return Command{app, [file, io]() {
                   sim::RunOptions options;
                   if (!file->empty()) {
                     auto setup = ValidateScenario(*file);
                     if (!setup) {
                       io.err << setup.error() << "\n";
                       return kExitBadInput;
                     }
                     options = setup->options;
                   }
                   io.out << FormatParameters(options);
                   return kExitSuccess;
                 }};
}

}  // namespace bipednav::cli
