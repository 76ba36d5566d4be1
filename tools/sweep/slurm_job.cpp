#include "tools/sweep/slurm_job.hpp"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <sstream>
#include <vector>

extern char** environ;

namespace bipednav::sweep {
namespace {

std::string Quote(const std::string& word) {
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
    << "exec " << Quote(j.program) << " sweep " << Quote(j.manifest) << " --out " << Quote(j.out_dir)
    << " --shard \"${SLURM_ARRAY_TASK_ID}/" << j.shards << "\" --jobs " << j.cpus_per_task;
  if (j.run_timeout_s > 0.0) s << " --run-timeout " << Number(j.run_timeout_s);
  s << "\n";
  return s.str();
}

Result<Submission> SubmitSbatch(const std::string& script, bool wait) {
  int pipe_fds[2];
  if (::pipe(pipe_fds) != 0) return MakeError(std::string("cannot run sbatch: ") + std::strerror(errno));
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], 1);
  posix_spawn_file_actions_adddup2(&actions, pipe_fds[1], 2);
  posix_spawn_file_actions_addclose(&actions, pipe_fds[0]);
  std::vector<std::string> args{"sbatch", "--parsable"};
  if (wait) args.push_back("--wait");
  args.push_back(script);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = -1;
  const int rc = posix_spawnp(&pid, "sbatch", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  ::close(pipe_fds[1]);
  if (rc != 0) {
    ::close(pipe_fds[0]);
    return MakeError(std::string("cannot run sbatch (is Slurm installed and on PATH?): ") + std::strerror(rc));
  }
  std::string output;
  char buffer[4096];
  for (ssize_t n; (n = ::read(pipe_fds[0], buffer, sizeof buffer)) > 0;) output.append(buffer, static_cast<std::size_t>(n));
  ::close(pipe_fds[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  Submission s;
  s.output = output;
  s.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  // --parsable prints "JOBID" or "JOBID;CLUSTER" on its first line.
  const std::string first = output.substr(0, output.find('\n'));
  s.job_id = first.substr(0, first.find(';'));
  if (s.job_id.empty() || s.job_id.find_first_not_of("0123456789") != std::string::npos) {
    return MakeError("sbatch refused the job (exit status " + std::to_string(s.exit_code) + "): " + output);
  }
  return s;
}

}  // namespace bipednav::sweep
