#include "tools/sweep/slurm_job.hpp"

#include <sstream>
#include <vector>

#include "tools/os/run_capture.hpp"

namespace bipednav::sweep {
namespace {

/// The word in single quotes for bash (a quote inside becomes '\'').
std::string ShellQuote(const std::string& word) {
  std::string q = "'";
  for (char c : word) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

std::string Number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

}  // namespace

std::string SbatchScript(const SlurmJob& j) {
  std::ostringstream s;
  s << "#!/bin/bash\n"
    << "# Written by `bipednav sweep --slurm` for the sweep " << j.name << ": " << j.shards
    << " array tasks, task I running shard I of " << j.shards << ".\n"
    << "#SBATCH --job-name=bipednav-" << j.name << "\n"
    << "#SBATCH --array=1-" << j.shards << (j.max_parallel > 0 ? "%" + std::to_string(j.max_parallel) : "") << "\n"
    << "#SBATCH --cpus-per-task=" << j.cpus_per_task << "\n"
    << "#SBATCH --ntasks=1\n"
    << "#SBATCH --output=" << j.out_dir << "/slurm/shard-%a.log\n";
  if (!j.partition.empty()) s << "#SBATCH --partition=" << j.partition << "\n";
  if (!j.time_limit.empty()) s << "#SBATCH --time=" << j.time_limit << "\n";
  s << "set -euo pipefail\n"
    << "exec " << ShellQuote(j.program) << " sweep " << ShellQuote(j.manifest) << " --out " << ShellQuote(j.out_dir)
    << " --shard \"${SLURM_ARRAY_TASK_ID}/" << j.shards << "\" --jobs " << j.cpus_per_task;
  if (j.run_timeout_s > 0.0) s << " --run-timeout " << Number(j.run_timeout_s);
  s << "\n";
  return s.str();
}

Result<Submission> SubmitSbatch(const std::string& script, bool wait) {
  std::vector<std::string> args{"sbatch", "--parsable"};
  if (wait) args.push_back("--wait");
  args.push_back(script);
  auto run = os::RunAndCapture(args);
  if (!run) return MakeError(run.error() + " (is Slurm installed and sbatch on PATH?)");
  const std::string& output = run->output;
  Submission s;
  s.output = output;
  s.exit_code = run->exit_code;
  // --parsable prints "JOBID" or "JOBID;CLUSTER" on its first line.
  const std::string first = output.substr(0, output.find('\n'));
  s.job_id = first.substr(0, first.find(';'));
  if (s.job_id.empty() || s.job_id.find_first_not_of("0123456789") != std::string::npos) {
    return MakeError("sbatch refused the job (exit status " + std::to_string(s.exit_code) + "): " + output);
  }
  return s;
}

}  // namespace bipednav::sweep
