// `bipednav sweep MANIFEST.yaml --out DIR [--jobs N] [--shard I/N] [--slurm ...]`: runs a
// manifest's scenarios x parameter sets x seeds, each run its own process of this program, and
// appends one results line per run (tools/sweep/). With --slurm it writes a job-array script
// instead and submits it. Exit 0 when every run of this process is recorded (whatever the runs'
// outcomes); 1 interrupted, or a run could not be started or recorded; 2 bad manifest or usage.
#include <sched.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string>

#include "tools/cli/build_info.hpp"
#include "tools/cli/command.hpp"
#include "tools/cli/parameters.hpp"
#include "tools/cli/scenario_setup.hpp"
#include "tools/os/atomic_file.hpp"
#include "tools/sweep/manifest.hpp"
#include "tools/sweep/results_file.hpp"
#include "tools/sweep/slurm_job.hpp"
#include "tools/sweep/sweep_runner.hpp"

namespace bipednav::cli {
namespace {

namespace fs = std::filesystem;

struct SweepOptions {
  std::string manifest;
  std::string out;
  int jobs = 0;  // 0: the cores this process may use
  std::string shard;
  double run_timeout = 0.0;
  bool no_progress = false;
  bool slurm = false;
  std::string partition;
  int max_parallel = 0;
  int shards = 0;  // 0: min(runs, 100)
  int cpus_per_task = 1;
  std::string time_limit;
  bool wait = false;
  bool no_submit = false;
  std::vector<CLI::Option*> slurm_only;
};

/// "1 run", "2 runs".
std::string Count(std::size_t n, const std::string& noun) { return std::to_string(n) + " " + noun + (n == 1 ? "" : "s"); }

/// Cores this process may use: SLURM_CPUS_PER_TASK inside a Slurm job, else its CPU affinity.
int UsableCores() {
  if (const char* slurm = std::getenv("SLURM_CPUS_PER_TASK")) {
    const int n = std::atoi(slurm);
    if (n > 0) return n;
  }
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return std::max(1, CPU_COUNT(&set));
  return static_cast<int>(std::max(1L, sysconf(_SC_NPROCESSORS_ONLN)));
}

void CheckParameter(const std::string& key, const sim::yaml::Field& value, sim::yaml::Diagnostics& diag) {
  sim::RunOptions scratch;
  ApplyParameter(key, value, diag, scratch);
}

/// A parameter set as the runs' `--set KEY=VALUE` items.
std::vector<std::string> SetItems(const nlohmann::json& parameters) {
  std::vector<std::string> sets;
  for (const auto& [key, value] : parameters.items()) sets.push_back(key + "=" + sweep::ParameterText(value));
  return sets;
}

/// The run's top speed (m/s) under `parameters`, set as the run sets them (--set); NaN when they
/// do not apply.
double MaxSpeed(const sim::Scenario& s, const nlohmann::json& parameters) {
  sim::RunOptions o;
  if (!ApplyParameterOverrides(s.nav, s.sensors, s.source, o)) return NAN;
  if (!ApplySetOptions(SetItems(parameters), o)) return NAN;
  return o.nav.local_planner.max_vel_x;
}

/// Builds runs as `bipednav run` builds them before its first step (scenario_setup.hpp: world,
/// sensors, navigator, every factory validating its part) and discards them: every scenario with
/// the first parameter set, and every other parameter set with the first scenario, so a
/// combination the run would refuse (exit 2) stops the sweep before anything runs. All problems.
Result<bool> ValidatePlan(const sweep::SweepPlan& plan) {
  auto models = ResolveModelPaths("", "");
  if (!models) return MakeError(models.error());
  std::string errors;
  const auto validate = [&](const sweep::ScenarioEntry& entry, const sweep::ParameterSet& set) {
    auto setup = LoadScenarioSetup(entry.path, *models);
    Result<bool> ok = setup ? ApplySetOptions(SetItems(set.values), setup->options) : MakeError(setup.error());
    if (ok) ok = ValidateRun(*setup);
    if (!ok) {
      errors += (errors.empty() ? "" : "\n") + ok.error() +
                (set.values.empty() ? std::string() : " (with parameters " + set.values.dump() + ")");
    }
  };
  for (const sweep::ScenarioEntry& entry : plan.scenarios) validate(entry, plan.parameter_sets.front());
  for (std::size_t p = 1; p < plan.parameter_sets.size() && !plan.scenarios.empty(); ++p) validate(plan.scenarios.front(), plan.parameter_sets[p]);
  if (!errors.empty()) return MakeError(errors);
  return true;
}

std::string ThisProgram() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("/proc/self/exe") : p.string();
}

int SubmitToSlurm(const SweepOptions& o, const sweep::SweepManifest& m, const sweep::SweepPlan& plan, const CommandIo& io) {
  sweep::SlurmJob job;
  job.name = m.name;
  job.program = ThisProgram();
  job.manifest = m.file.string();
  job.out_dir = fs::absolute(o.out).lexically_normal().string();
  const int runs = static_cast<int>(plan.runs.size());
  job.shards = o.shards > 0 ? std::min(o.shards, runs) : std::min(runs, 100);
  job.cpus_per_task = o.cpus_per_task;
  job.max_parallel = o.max_parallel;
  job.partition = o.partition;
  job.time_limit = o.time_limit;
  job.run_timeout_s = o.run_timeout;
  if (job.out_dir.find_first_of(" \t\n'\"%\\") != std::string::npos) {
    io.err << "bipednav sweep: --slurm needs an --out path without spaces, quotes, % or \\ (sbatch directives "
              "cannot hold them), got '" << job.out_dir << "'\n";
    return kExitBadInput;
  }
  const std::string script = job.out_dir + "/slurm/sweep.sbatch";
  if (auto written = os::WriteFileAtomically(script, sweep::SbatchScript(job)); !written) {
    io.err << "bipednav sweep: --out: " << written.error() << "\n";
    return kExitBadInput;
  }
  io.out << "bipednav sweep: " << runs << " runs in " << job.shards << " array tasks: " << script << "\n";
  if (o.no_submit) return kExitSuccess;
  if (o.wait) io.out << "bipednav sweep: submitting and waiting for the job to end (sbatch --wait)\n" << std::flush;
  auto submitted = sweep::SubmitSbatch(script, o.wait);
  if (!submitted) {
    io.err << "bipednav sweep: " << submitted.error() << "\n";
    return kExitRunFailed;
  }
  io.out << "bipednav sweep: submitted job " << submitted->job_id << " (squeue -j " << submitted->job_id
         << "; task logs in " << job.out_dir << "/slurm/); then: bipednav report " << o.out << " --out REPORT\n";
  if (o.wait && submitted->exit_code != 0) {
    io.err << "bipednav sweep: job " << submitted->job_id << " ended with exit status " << submitted->exit_code << "\n";
    return kExitRunFailed;
  }
  return kExitSuccess;
}

int RunSweepCommand(const SweepOptions& o, const CommandIo& io) {
  if (!o.slurm) {
    for (const CLI::Option* opt : o.slurm_only) {
      if (opt->count() > 0) {
        io.err << "bipednav sweep: " << opt->get_name() << " needs --slurm\n";
        return kExitBadInput;
      }
    }
  }
  std::pair<int, int> shard{0, 0};
  if (!o.shard.empty()) {
    if (o.slurm) {
      io.err << "bipednav sweep: --shard and --slurm exclude each other (the job's tasks take the shards)\n";
      return kExitBadInput;
    }
    auto parsed = sweep::ParseShard(o.shard);
    if (!parsed) {
      io.err << "bipednav sweep: --shard: " << parsed.error() << "\n";
      return kExitBadInput;
    }
    shard = *parsed;
  }
  auto manifest = sweep::LoadManifest(o.manifest, CheckParameter);
  if (!manifest) {
    io.err << manifest.error() << "\n";
    return kExitBadInput;
  }
  auto plan = sweep::PlanSweep(*manifest, o.out);
  if (!plan) {
    io.err << plan.error() << "\n";
    return kExitBadInput;
  }
  if (auto valid = ValidatePlan(*plan); !valid) {
    io.err << valid.error() << "\n";
    return kExitBadInput;
  }
  if (o.slurm) return SubmitToSlurm(o, *manifest, *plan, io);

  sweep::SweepRunOptions run;
  run.out_dir = fs::absolute(o.out).lexically_normal();
  run.shard = shard.first;
  run.shards = shard.second;
  const int cores = UsableCores();
  run.jobs = o.jobs > 0 ? o.jobs : cores;
  run.threads_per_run = std::max(1, cores / run.jobs);
  run.run_timeout_s = o.run_timeout;
  run.program = "/proc/self/exe";
  run.revision = BuildRevision();
  run.live_progress = !o.no_progress && isatty(STDERR_FILENO);
  run.max_speed = MaxSpeed;
  io.err << "bipednav sweep: " << manifest->name << ": " << Count(plan->runs.size(), "run") << " ("
         << Count(plan->scenarios.size(), "scenario") << " x " << Count(plan->parameter_sets.size(), "parameter set")
         << " x " << (manifest->seeds.empty() ? std::string("their own seed") : Count(manifest->seeds.size(), "seed"))
         << ")" << (run.shards > 0 ? ", shard " + o.shard : std::string()) << ", " << run.jobs << " at once\n";
  auto summary = sweep::RunSweep(*manifest, *plan, run, io.err);
  if (!summary) {
    io.err << "bipednav sweep: " << summary.error() << "\n";
    return kExitBadInput;
  }
  const std::string results = sweep::ResultsPath(run.out_dir, run.shard, run.shards).string();
  io.err << "bipednav sweep: " << Count(static_cast<std::size_t>(summary->recorded), "run") << " recorded now ("
         << summary->succeeded << " succeeded), " << summary->skipped << " before, in " << results << "\n";
  if (summary->interrupted) {
    io.err << "bipednav sweep: interrupted; run the same command again to finish (recorded runs are kept)\n";
    return kExitRunFailed;
  }
  if (summary->not_started > 0) return kExitRunFailed;
  io.err << "bipednav sweep: next: bipednav report " << o.out << " --out REPORT\n";
  return kExitSuccess;
}

}  // namespace

Command AddSweepCommand(CLI::App& parent, const CommandIo& io) {
  auto o = std::make_shared<SweepOptions>();
  CLI::App* app = parent.add_subcommand(
      "sweep", "Run a manifest of scenarios x parameter sets x seeds, each run its own process; results to "
               "DIR/results.jsonl (resumable); --slurm submits it as a Slurm job array");
  app->add_option("MANIFEST.yaml", o->manifest, "The sweep manifest (docs/experiments.md)")->required()->type_name("");
  app->add_option("--out", o->out, "Sweep folder: results, generated scenarios, run logs (created if missing)")
      ->required()->type_name("DIR");
  app->add_option("--jobs", o->jobs, "Runs at once (default: the number of cores this process may use); each run "
                                     "gets --threads cores / jobs")
      ->check(CLI::Range(1, 1024))->type_name("N");
  app->add_option("--shard", o->shard, "Run only shard I of N (every N-th run from run I), recorded in "
                                       "DIR/shards/results-I-of-N.jsonl")->type_name("I/N");
  app->add_option("--run-timeout", o->run_timeout, "Wall seconds a run may take before it is killed and recorded "
                                                   "as such (default 120 + 10 x the scenario's duration)")
      ->check(CLI::PositiveNumber)->type_name("SECONDS");
  app->add_flag("--no-progress", o->no_progress, "No progress bar (it is shown only on a terminal; elsewhere one "
                                                 "line per run)");
  app->add_flag("--slurm", o->slurm, "Write DIR/slurm/sweep.sbatch (a job array, one task per shard) and submit it "
                                     "with sbatch");
  o->slurm_only.push_back(app->add_option("--partition", o->partition, "With --slurm: the partition (default: the "
                                                                     "cluster's)")->type_name("P"));
  o->slurm_only.push_back(app->add_option("--max-parallel", o->max_parallel, "With --slurm: array tasks at once at "
                                                                           "most (--array=1-N%K)")
                              ->check(CLI::Range(1, 100000))->type_name("K"));
  o->slurm_only.push_back(app->add_option("--shards", o->shards, "With --slurm: array tasks (default: the number "
                                                                 "of runs, at most 100)")
                              ->check(CLI::Range(1, 100000))->type_name("N"));
  o->slurm_only.push_back(app->add_option("--cpus-per-task", o->cpus_per_task, "With --slurm: cores per task, and "
                                                                             "its --jobs (default 1)")
                              ->check(CLI::Range(1, 1024))->type_name("C"));
  o->slurm_only.push_back(app->add_option("--time", o->time_limit, "With --slurm: sbatch --time per task (default: "
                                                                   "the partition's)")->type_name("LIMIT"));
  o->slurm_only.push_back(app->add_flag("--wait", o->wait, "With --slurm: wait until the job has ended (sbatch --wait); "
                                                           "exit 1 if a task failed"));
  o->slurm_only.push_back(app->add_flag("--no-submit", o->no_submit, "With --slurm: only write the script"));
  app->footer("Exit status: 0 every run of this process recorded (whatever its outcome); 1 interrupted, or a run "
              "could not be started or recorded (rerun to resume); 2 bad manifest or usage.");
  return Command{app, [o, io]() { return RunSweepCommand(*o, io); }};
}

}  // namespace bipednav::cli
