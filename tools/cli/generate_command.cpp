// `bipednav generate KIND --count N --seed S --out DIR [--difficulty D]`: writes N procedural
// scenario files DIR/KIND_dDDD_sS_III.yaml (sim/worldgen/generator.hpp), each valid for `bipednav
// check` and feasible by construction; the same arguments give byte-identical files, and world i
// does not depend on N. One line per file on stdout. Exit 0; 1 when a world cannot be generated
// (a generator defect, named); 2 bad arguments or an unwritable folder.
#include <memory>
#include <string>

#include "sim/worldgen/generator.hpp"
#include "sim/worldgen/scenario_writer.hpp"
#include "tools/cli/command.hpp"
#include "tools/os/atomic_file.hpp"

namespace bipednav::cli {
namespace {

struct GenerateOptions {
  std::string kind;
  int count = 1;
  std::uint64_t seed = 0;
  std::string out;
  double difficulty = 0.5;
};

int RunGenerate(const GenerateOptions& o, const CommandIo& io) {
  auto family = sim::ParseWorldFamily(o.kind);
  if (!family) {
    io.err << "bipednav generate: KIND: " << family.error() << "\n";
    return kExitBadInput;
  }
  auto pct = sim::DifficultyPercent(o.difficulty);
  if (!pct) {
    io.err << "bipednav generate: --difficulty: " << pct.error() << "\n";
    return kExitBadInput;
  }
  for (int i = 0; i < o.count; ++i) {
    auto world = sim::GenerateWorld(sim::GenerateRequest{*family, *pct, o.seed, i});
    if (!world) {
      io.err << "bipednav generate: " << world.error() << "\n";
      return kExitRunFailed;
    }
    const std::string path = o.out + "/" + world->name + ".yaml";
    auto written = os::WriteFileAtomically(path, world->yaml);
    if (!written) {
      io.err << "bipednav generate: --out: " << written.error() << "\n";
      return kExitBadInput;
    }
    io.out << path << ": route " << sim::FormatFixed3(world->route_length_m) << " m, duration "
           << sim::FormatFixed3(world->duration_s) << " s, " << world->summary << "\n";
  }
  return kExitSuccess;
}

}  // namespace

Command AddGenerateCommand(CLI::App& parent, const CommandIo& io) {
  auto o = std::make_shared<GenerateOptions>();
  CLI::App* app = parent.add_subcommand(
      "generate", "Write procedural scenario files (forest, rooms, pedestrians, open), each valid and feasible by "
                  "construction; the same arguments give the same files");
  app->add_option("KIND", o->kind,
                  "Family: forest (BARN-style obstacle course), rooms (rooms and doorways, maze-like when hard), "
                  "pedestrians (crossing, head_on, overtaking, group, doorway, stop_in_path), open (sparse "
                  "structure: few landmarks, no walls)")
      ->required()->type_name("");
  app->add_option("--count", o->count, "How many worlds (default 1)")->check(CLI::Range(1, 100000))->type_name("N");
  app->add_option("--seed", o->seed, "Seed of the worlds (default 0); world i of a seed is the same for any --count")
      ->type_name("S");
  app->add_option("--out", o->out, "Folder to write KIND_dDDD_sS_III.yaml into (created if missing)")
      ->required()->type_name("DIR");
  app->add_option("--difficulty", o->difficulty,
                  "In [0, 1], steps of 0.01 (default 0.5): density and gaps, room count and doorway width, "
                  "walking speed, crowd and corridor width, landmark count (docs/experiments.md)")
      ->type_name("D");
  app->footer("Exit status: 0 written; 1 a world could not be generated; 2 bad arguments or an unwritable folder.");
  return Command{app, [o, io]() { return RunGenerate(*o, io); }};
}

}  // namespace bipednav::cli
